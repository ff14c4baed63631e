#pragma once
/// \file MeshView.h
/// The studio's 2-D view of a document: input points and curves, the mesh with its edges, and one field
/// (model/Fields.h) drawn over it: cells coloured by a per-cell value or by a per-vertex value interpolated
/// across them, a colour bar titled with the quantity and its range, and contour lines of a per-vertex field.
/// Drives the camera itself (parallel projection): drag to pan, wheel to zoom about the cursor, F or
/// fitToView() to fit. The camera stays where the user left it when the document changes; it is refitted
/// only for a new file (Document::replaced) or on request. A click picks the cell under the cursor and
/// reports the values interpolated there.

#include <vtkSmartPointer.h>

#include <QPoint>
#include <array>
#include <memory>
#include <optional>

#include "model/Document.h"
#include "model/Fields.h"
#include "quality/CellQuality.h"
#include "render/VtkRenderWidget.h"
#include "vtk/IncrementalUpdate.h"

class vtkActor;
class vtkLookupTable;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkScalarBarActor;

namespace harley::ui {

class EditTool;

class MeshView : public VtkRenderWidget {
  Q_OBJECT
 public:
  /// The uniform colour of cells when no field colours them (the GUI tests look for it).
  static constexpr double kMeshColour[3] = {0.56, 0.74, 0.93};
  /// The contour lines' colour.
  static constexpr double kContourColour[3] = {0.0, 0.0, 0.0};

  explicit MeshView(QWidget* parent = nullptr);
  ~MeshView() override;

  /// Rebuilds the scene from the document (call on Document::changed); the camera stays.
  void showDocument(const Document& document);
  /// After an edit of the mesh shown (Document::editChanges): updates only the changed points and cells
  /// of the render data (vtk/IncrementalUpdate), or rebuilds the mesh's data when that cannot be done by
  /// parts (a whole-domain change); the field and contours follow; the camera stays.
  void applyEdit(const MeshSnapshot& snapshot, const EditChanges& changes);
  /// The mesh's render data set (for tests: it must equal a rebuild's after any edit); null without a mesh.
  vtkPolyData* meshData() const;
  /// How many edits were applied by parts, and how many needed a rebuild, since the view was made.
  int incrementalUpdates() const { return incrementalUpdates_; }
  int rebuildUpdates() const { return rebuildUpdates_; }

  /// The editing tool that takes left-button presses (null: the left button pans and picks). Not owned.
  void setTool(EditTool* tool);
  EditTool* tool() const { return tool_; }
  /// Lines drawn over the mesh (a tool's rubber band, a preview of the cells a move affects); each polyline
  /// is closed when `closed`. Empty clears them.
  void setOverlay(const std::vector<std::vector<Point2>>& polylines, bool closed = false);
  /// Segments the overlay draws now.
  long long overlayLineCount() const;
  /// Widget position of a world point (the inverse of worldAt), for tools and tests.
  QPointF widgetAt(const Point2& world) const;

  /// What colours the cells (re-evaluated on every document change).
  void setColourBy(const ColourBy& choice);
  const ColourBy& colourBy() const { return colourBy_; }
  /// Shorthand: a cell-quality measure, or uniform with nullopt.
  void setColouring(std::optional<CellMeasure> measure);
  /// The field shown (nullopt when uniform, or when the choice needs a solution the document lacks).
  const std::optional<MeshField>& field() const { return field_; }
  /// The colour bar's title as shown ("Density\n0.5 .. 1.7"), empty when it is hidden.
  QString colourBarTitle() const;
  /// The name of the data array the mesh mapper colours by (empty when uniform).
  QString colourArrayName() const;

  /// Contour lines of the per-vertex field (the flow scalar shown, or the one the measure is taken of).
  void setContours(bool on, int levels);
  bool contoursOn() const { return contoursOn_; }
  int contourLevels() const { return contourLevels_; }
  /// Line segments of the contour lines drawn now, solid and dashed (0 when off or nothing to contour).
  long long contourLineCount() const { return contourSegments_ + dashedContourSegments_; }
  /// Of them, the segments of the levels drawn dashed (below the field's dashBelow), and the dash pieces
  /// drawn for them.
  long long dashedContourLineCount() const { return dashedContourSegments_; }
  long long contourDashCount() const;
  /// The contour levels drawn now, solid and dashed.
  const std::vector<double>& solidContourLevels() const { return solidLevels_; }
  const std::vector<double>& dashedContourLevels() const { return dashedLevels_; }

  /// Draws input curve `k` (0-based) in red, to show where an error is, and marks its point `point` (0-based,
  /// -1 for none); k = -1 clears it.
  void highlightCurve(int k, int point = -1);
  int highlightedCurve() const { return highlighted_; }
  /// Fits the camera to what is shown.
  void fitToView();
  /// World coordinates under a widget position.
  Point2 worldAt(const QPointF& widgetPos) const;

  /// What a pick at a world point finds.
  struct Probe {
    bool inCell = false;
    std::size_t cellIndex = 0;  ///< 0-based, in the grid's cell order
    TriangleId slot = kNoId;
    std::array<VertexId, 3> corners{};
    std::array<double, 3> weights{};   ///< barycentric weights of the corners at the point
    VertexId nearest = kNoId;          ///< the corner nearest the point
    std::optional<Conserved> u;        ///< the solution interpolated at the point
    std::optional<double> fieldValue;  ///< the shown field there (interpolated when per vertex)
  };
  Probe probe(const Point2& at) const;

 signals:
  /// A click picked something; the text describes the cell and the values there (empty when nothing is
  /// under it).
  void picked(const QString& description);
  /// The same click, as the world point it was at.
  void pickedAt(const harley::Point2& at);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void buildMeshActor();
  void applyField();
  void applyContours();
  QString describe(const Point2& at) const;
  double worldPerDevicePixel() const;

  MeshSnapshot snapshot_;
  ColourBy colourBy_;
  std::optional<MeshField> field_;
  bool contoursOn_ = false;
  int contourLevels_ = 10;
  vtkSmartPointer<vtkActor> meshActor_, pointsActor_, curvesActor_, highlightActor_, contourActor_,
      dashedContourActor_;
  vtkSmartPointer<vtkPolyData> meshData_;
  long long contourSegments_ = 0, dashedContourSegments_ = 0;
  std::vector<double> solidLevels_, dashedLevels_;
  std::vector<std::vector<Point2>> curves_;
  int highlighted_ = -1;
  vtkSmartPointer<vtkPolyDataMapper> meshMapper_;
  vtkSmartPointer<vtkLookupTable> lookupTable_;
  vtkSmartPointer<vtkScalarBarActor> scalarBar_;
  QPoint pressPos_, lastPos_;
  bool dragging_ = false;
  EditTool* tool_ = nullptr;
  bool toolDragging_ = false;
  vtkSmartPointer<vtkActor> overlayActor_;
  vtkSmartPointer<vtkPolyData> overlayData_;
  vtkio::IncrementalMeshData incremental_;
  int incrementalUpdates_ = 0, rebuildUpdates_ = 0;
};

}  // namespace harley::ui
