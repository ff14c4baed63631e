#pragma once
/// \file MeshView.h
/// The studio's 2-D view of a document: input points and curves, the mesh with its edges, colouring of the
/// cells by a quality measure with a colour bar. Drives the camera itself (parallel projection): drag to
/// pan, wheel to zoom about the cursor, F or fitToView() to fit; a click picks the cell and the nearest
/// vertex under the cursor.

#include <vtkSmartPointer.h>

#include <QPoint>
#include <memory>
#include <optional>

#include "model/Document.h"
#include "quality/CellQuality.h"
#include "render/VtkRenderWidget.h"

class vtkActor;
class vtkLookupTable;
class vtkPolyDataMapper;
class vtkScalarBarActor;

namespace harley::ui {

class MeshView : public VtkRenderWidget {
  Q_OBJECT
 public:
  /// The uniform colour of cells when no measure colours them (the GUI tests look for it).
  static constexpr double kMeshColour[3] = {0.56, 0.74, 0.93};

  explicit MeshView(QWidget* parent = nullptr);
  ~MeshView() override;

  /// Rebuilds the scene from the document (call on Document::changed).
  void showDocument(const Document& document);
  /// Colours the cells by `measure`, or uniformly with nullopt.
  void setColouring(std::optional<CellMeasure> measure);
  std::optional<CellMeasure> colouring() const { return colouring_; }
  /// Draws input curve `k` (0-based) in red, to show where an error is; -1 clears it.
  void highlightCurve(int k);
  int highlightedCurve() const { return highlighted_; }
  /// Fits the camera to what is shown.
  void fitToView();
  /// World coordinates under a widget position.
  Point2 worldAt(const QPointF& widgetPos) const;

 signals:
  /// A click picked something; the text describes the cell and vertex (empty when nothing is under it).
  void picked(const QString& description);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void applyColouring();
  QString describe(const Point2& at) const;
  double worldPerDevicePixel() const;

  std::shared_ptr<const Mesh> mesh_;
  std::optional<CellMeasure> colouring_;
  vtkSmartPointer<vtkActor> meshActor_, pointsActor_, curvesActor_, highlightActor_;
  std::vector<std::vector<Point2>> curves_;
  int highlighted_ = -1;
  vtkSmartPointer<vtkPolyDataMapper> meshMapper_;
  vtkSmartPointer<vtkLookupTable> lookupTable_;
  vtkSmartPointer<vtkScalarBarActor> scalarBar_;
  QPoint pressPos_, lastPos_;
  bool dragging_ = false;
};

}  // namespace harley::ui
