#pragma once
/// \file MeshView.h
/// The studio's 2-D view of a document: input points and curves, the mesh with its edges, and one field
/// (model/Fields.h) drawn over it: cells coloured by a per-cell value or by a per-vertex value interpolated
/// across them, a legend at the right edge (render/ColourLegend.h: the quantity and its range over a colour
/// ramp, or a swatch per part), and contour lines of a per-vertex field. A fit leaves the legend's width
/// free. Drives the camera itself (parallel projection): drag to pan, wheel to zoom about the cursor,
/// shift-drag (or a drag after armBoxZoom()) to zoom to a box, F or fitToView() to fit. The camera stays
/// where the user left it when the document changes; it is refitted only for a new file (Document::replaced)
/// or on request. A click picks the cell under the cursor, outlines it and reports the values interpolated
/// there. Display options (render/DisplayOptions.h): edges (automatic: hidden when denser than a few pixels),
/// vertices, curves (an opened grid's too), cell numbers (when few are in view), a scale bar, and a quality
/// threshold. The view draws in coordinates normalised by the content's bounds (render/RenderData.h), so
/// meshes of any size render alike; everything it reports is in model units. The layout of its VTK data
/// is documented in render/RenderData.h. While a pan or zoom of a large mesh is in progress it draws a
/// coarse copy instead (render/InteractionLod.h), and the full mesh when the move stops.
///
/// The picture of a large mesh (backgroundCells() cells or more) is built on a worker (render/MeshScene.h):
/// after a change of the document, the colouring, the contours or the threshold the previous picture stays
/// (scenePending()) until the new one is ready, which is then installed on the GUI thread (sceneReady());
/// a newer change supersedes a build under way. The worker reads the live document only until it has its
/// points, cells and field, and the document's aboutToChange stops it there first (the view then builds
/// again on its changeAbandoned() when the change does not happen). A small mesh's picture is built at once.
/// Screenshots and tests that look at the view's data after a change call waitForScene() first.
///
/// Before there is a mesh, a colouring by the size field draws h over the input's domain instead
/// (render/SizeFieldPicture.h: a grid's squares inside the curves), with the same lookup table, legend and
/// contour lines, built on the worker too (it reads no document).

#include <vtkSmartPointer.h>

#include <QPoint>
#include <QPointer>
#include <array>
#include <memory>
#include <optional>

#include "model/Document.h"
#include "model/Fields.h"
#include "quality/CellQuality.h"
#include "render/DisplayOptions.h"
#include "render/MeshScene.h"
#include "render/RenderData.h"
#include "render/SizeFieldPicture.h"
#include "render/VtkRenderWidget.h"
#include "vtk/IncrementalUpdate.h"

class QRubberBand;
class QTimer;
class vtkActor;
class vtkObject;
class vtkLookupTable;
class vtkMatrix4x4;
class vtkPolyData;
class vtkPolyDataMapper;

namespace harley::ui {

class BackgroundTask;
class CellNumbers;
class ColourLegend;
class EditTool;
class InteractionLod;
class ScaleBar;

class MeshView : public VtkRenderWidget {
  Q_OBJECT
 public:
  /// The uniform colour of cells when no field colours them (the GUI tests look for it).
  static constexpr double kMeshColour[3] = {0.56, 0.74, 0.93};
  /// The contour lines' colour.
  static constexpr double kContourColour[3] = {0.0, 0.0, 0.0};

  explicit MeshView(QWidget* parent = nullptr);
  ~MeshView() override;

  /// Rebuilds the scene from the document (call on Document::changed); the camera stays. For a large mesh
  /// the scene is built on a worker: this returns at once and the previous picture stays until it is ready.
  void showDocument(const Document& document);

  /// Meshes of at least this many cells get their scene built on a worker (measured: docs/performance.md).
  static constexpr std::size_t kBackgroundCells = 50'000;
  void setBackgroundCells(std::size_t cells) { backgroundCells_ = cells; }
  std::size_t backgroundCells() const { return backgroundCells_; }
  /// Whether the picture shown is not the document's yet (its scene is being built on the worker).
  bool scenePending() const { return scenePending_; }
  /// Blocks, without running the event loop, until the document's scene is installed (batch mode's
  /// screenshots; tests that inspect the view's data after a change of a large mesh). With `fullDetail`,
  /// the coarse copy a new large picture is first drawn as gives way to the mesh too (unless a pan is under
  /// way).
  void waitForScene(bool fullDetail = false);
  /// How many scenes were built on the worker since the view was made.
  int backgroundBuilds() const { return backgroundBuilds_; }
  /// After an edit of the mesh shown (Document::editChanges): updates only the changed points and cells
  /// of the render data (vtk/IncrementalUpdate) when every cell is shown, or rebuilds the mesh's points and
  /// cells when that cannot be done by parts (a whole-domain change, a quality threshold on); the field,
  /// contours, vertices, curves and pick follow; the camera stays.
  void applyEdit(const DocumentView& snapshot, const EditChanges& changes);
  /// The mesh's render data set (for tests: without a threshold it must equal a rebuild's after any edit);
  /// null without a mesh.
  vtkPolyData* meshData() const;
  /// How many edits were applied by parts, and how many needed a rebuild, since the view was made.
  int incrementalUpdates() const { return incrementalUpdates_; }
  int rebuildUpdates() const { return rebuildUpdates_; }

  /// The editing tool that takes plain left-button presses (null: the left button pans and picks); a
  /// shift-drag zooms to a box whatever the tool. Not owned.
  void setTool(EditTool* tool);
  EditTool* tool() const { return tool_; }
  /// Lines drawn over the mesh in model coordinates (a tool's rubber band, a preview of the cells a move
  /// affects); each polyline is closed when `closed`. Empty clears them.
  void setOverlay(const std::vector<std::vector<Point2>>& polylines, bool closed = false);
  /// Segments the overlay draws now.
  long long overlayLineCount() const;
  /// Widget position of a world (model) point (the inverse of worldAt), for tools and tests.
  QPointF widgetAt(const Point2& world) const;

  /// What colours the cells (re-evaluated on every document change).
  void setColourBy(const ColourBy& choice);
  const ColourBy& colourBy() const { return colourBy_; }
  /// Shorthand: a cell-quality measure, or uniform with nullopt.
  void setColouring(std::optional<CellMeasure> measure);
  /// The field shown (nullopt when uniform, or when the choice needs a solution the document lacks).
  const std::optional<MeshField>& field() const { return field_; }
  /// The legend's title as shown ("Density\n0.5 .. 1.7"; "Part" for the parts), empty when it is hidden.
  QString colourBarTitle() const;
  /// The legend (its entries, and its box as last laid out).
  const ColourLegend& legend() const { return *legend_; }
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
  /// Model coordinates under a widget position.
  Point2 worldAt(const QPointF& widgetPos) const;

  /// The display toggles and the quality threshold (nullopt: every cell is shown).
  void setDisplayOptions(const DisplayOptions& options);
  const DisplayOptions& displayOptions() const { return options_; }
  void setThreshold(const std::optional<CellThreshold>& threshold);
  const std::optional<CellThreshold>& threshold() const { return threshold_; }
  /// The next drag (without shift) zooms to the box it spans.
  void armBoxZoom(bool on);
  bool boxZoomArmed() const { return boxZoomArmed_; }
  /// Zooms so the model-coordinate box [x0, x1] x [y0, y1] fills the view.
  void zoomToBox(const Point2& a, const Point2& b);

  /// What is drawn now (for the panels and the tests).
  long long shownCellCount() const { return static_cast<long long>(slots_.size()); }
  bool edgesDrawn() const { return edgesDrawn_; }
  bool verticesDrawn() const;
  bool curvesDrawn() const;
  int cellNumberCount() const;
  bool scaleBarDrawn() const;
  const ScaleBar& scaleBar() const { return *scaleBar_; }
  /// The level of detail drawn while the camera moves (its thresholds can be changed, for tests).
  InteractionLod& lod() { return *lod_; }
  const InteractionLod& lod() const { return *lod_; }
  /// Whether the coarse copy is drawn instead of the mesh now (a pan or zoom of a large mesh under way, or
  /// a new large mesh's first kLodIdleMs; edges and vertices are not drawn then).
  bool lodShown() const;
  /// The full mesh comes back this long after the last wheel step (after a pan: at the button's release)
  /// and after a new large mesh was shown.
  static constexpr int kLodIdleMs = 250;
  /// Why edges or cell numbers are not drawn although asked for ("" when nothing to say).
  const QString& displayNote() const { return note_; }
  /// The picked cell's triangle slot (outlined), if any.
  std::optional<TriangleId> pickedCell() const { return picked_; }
  /// Centres the view on the cell in triangle slot `slot` (zooming in until the cell is about a tenth of the
  /// view's height, never out), outlines it as the picked cell and reports it as a click there does
  /// (picked, pickedAt).
  void focusCell(TriangleId slot);
  /// Outlines these triangles (model coordinates: the Quality panel's worst cells) over the mesh, until
  /// replaced; empty clears them.
  void setMarkedCells(const std::vector<std::array<Point2, 3>>& cells);
  std::size_t markedCellCount() const { return markedCells_; }
  /// The view in model units: its centre and half its height.
  struct ModelWindow {
    Point2 centre;
    double halfHeight = 0.0;
  };
  ModelWindow modelWindow() const;
  /// Model to render coordinates (see render/RenderData.h).
  const ViewFrame& frame() const { return frame_; }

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
  /// The view shows the document as it is now (after showDocument or applyEdit); pickedCell() tells
  /// whether the pick survived (a whole new mesh drops it, an edit keeps it while its cell is one).
  void shown();
  /// The cursor moved over the view: its model coordinates.
  void cursorMoved(double x, double y);
  /// displayNote() changed.
  void displayNoteChanged(const QString& note);
  /// Whether edges are drawn changed (automatic edges follow the zoom).
  void edgesDrawnChanged(bool drawn);
  /// A box zoom armed with armBoxZoom() was made (or disarmed).
  void boxZoomArmedChanged(bool armed);
  /// The document's scene was installed (at once for a small mesh, from the worker for a large one).
  void sceneReady();

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  /// Takes Esc from the window's Cancel shortcut while a box zoom or a tool's drag is in progress.
  bool event(QEvent* event) override;

 private:
  /// Follows `document`'s aboutToChange and changeAbandoned (once per document).
  void watch(const Document& document);
  /// Before the document changes: a worker still reading it stops (the view builds again after).
  void documentAboutToChange();
  /// Builds the scene of snapshot_ (which has a mesh): at once for a small mesh, else on the worker.
  void requestScene();
  SceneRequest sceneRequest() const;
  /// Whether scenes of the mesh shown are built on the worker.
  bool buildsInBackground() const;
  /// Shows a built scene: its data, actors, field colours, contours and level of detail; the camera stays.
  void installScene(MeshScene scene);
  /// Removes the mesh's actors and data (before a new scene, or for a document without a mesh).
  void clearMesh();
  void installContours(SceneContours contours);
  /// Without a mesh: h over the input's domain (render/SizeFieldPicture.h) with its contour lines when the
  /// view colours by a size field, built on the worker (scenePending() until it is installed), else
  /// nothing; field_ is then the picture's.
  void showFieldPicture();
  void installPicture(SizeFieldPicture picture, SceneContours contours);
  /// The data set the field colours and the contours follow: the mesh's, else the picture's (or null).
  vtkPolyData* colouredData() const;
  /// The mesh mapper's colouring and the colour bar for field_.
  void applyFieldColours();
  /// What follows the mesh's points and cells: bounds and frame, mean edge, curves, vertices, pick.
  void meshGeometryChanged();
  void buildCurves();
  /// The markers' legend when the view colours the curves by marker and no field has the legend.
  void showMarkerLegend();
  void applyOptions();
  /// After every camera change: automatic edges, cell numbers and the scale bar follow the zoom.
  void cameraChanged();
  /// The coarse copy or the mesh, as the move in progress asks (also before every render).
  void applyLod();
  /// A pan or zoom stopped: full detail again.
  void endMove();
  void updateNote();
  void showPick();
  void setFrame(const ViewFrame& frame);
  void frameProps(vtkObject*, unsigned long, void*);
  Point2 renderAt(const QPointF& widgetPos) const;
  void applyField();
  void layoutLegend();
  void applyContours();
  QString describe(const Point2& at) const;
  double worldPerDevicePixel() const;

  DocumentView snapshot_;  ///< the document shown (as of its last change: every change updates it)
  QPointer<const Document> document_;  ///< the document last shown (its aboutToChange is followed)
  QMetaObject::Connection aboutToChange_, changeAbandoned_;
  std::vector<std::vector<Point2>> inputCurves_;  ///< the input's curves, drawn when the mesh has none
  // The scene's build: the worker, the gate of the build under way, the request's generation.
  std::unique_ptr<BackgroundTask> sceneTask_;
  std::shared_ptr<SceneGate> gate_;
  quint64 sceneGeneration_ = 0;
  bool scenePending_ = false, sceneOutOfDate_ = false, fitPending_ = false;
  std::size_t backgroundCells_ = kBackgroundCells;
  int backgroundBuilds_ = 0;
  ColourBy colourBy_;
  std::optional<MeshField> field_;
  bool contoursOn_ = false;
  int contourLevels_ = 10;
  vtkSmartPointer<vtkActor> meshActor_, pointsActor_, curvesActor_, highlightActor_, contourActor_,
      dashedContourActor_;
  vtkSmartPointer<vtkPolyData> meshData_;
  /// h before meshing (showFieldPicture): its data and actor, and the mapper the field colours then.
  vtkSmartPointer<vtkPolyData> pictureData_;
  vtkSmartPointer<vtkActor> pictureActor_;
  vtkSmartPointer<vtkPolyDataMapper> pictureMapper_;
  long long contourSegments_ = 0, dashedContourSegments_ = 0;
  std::vector<double> solidLevels_, dashedLevels_;
  std::vector<std::vector<Point2>> curves_;
  int highlighted_ = -1;
  vtkSmartPointer<vtkPolyDataMapper> meshMapper_;
  vtkSmartPointer<vtkLookupTable> lookupTable_;
  std::unique_ptr<ColourLegend> legend_;
  bool curvesByMarker_ = false;  ///< the curves' actor has its markers' colours
  QPoint pressPos_, lastPos_;
  bool dragging_ = false;
  // Display options, the frame and what they build.
  DisplayOptions options_;
  std::optional<CellThreshold> threshold_;
  ViewFrame frame_;
  ModelBounds bounds_;
  vtkSmartPointer<vtkMatrix4x4> frameMatrix_;
  std::vector<TriangleId> slots_;        ///< VTK cell k of meshData_ is triangle slot slots_[k]
  std::vector<std::size_t> cellNumber_;  ///< per slot: its number in the grid (1-based), built lazily
  double meanEdge_ = 0.0;                ///< model units
  bool edgesDrawn_ = false;
  QString edgeNote_, numbersNote_, note_;
  vtkSmartPointer<vtkActor> verticesActor_, pickActor_;
  std::unique_ptr<ScaleBar> scaleBar_;
  std::unique_ptr<CellNumbers> cellNumbers_;
  std::optional<TriangleId> picked_;
  vtkSmartPointer<vtkActor> marksActor_;
  std::size_t markedCells_ = 0;
  QRubberBand* band_ = nullptr;
  bool boxZoomArmed_ = false, boxing_ = false;
  unsigned long frameObserver_ = 0;
  // Editing: the active tool, its overlay, and the incremental update's state (valid without a threshold).
  EditTool* tool_ = nullptr;
  bool toolDragging_ = false;
  vtkSmartPointer<vtkActor> overlayActor_;
  vtkSmartPointer<vtkPolyData> overlayData_;
  vtkio::IncrementalMeshData incremental_;
  bool incrementalValid_ = false;
  int incrementalUpdates_ = 0, rebuildUpdates_ = 0;
  // The level of detail: whether a pan or zoom is under way, and the timer that ends a zoom.
  std::unique_ptr<InteractionLod> lod_;
  bool moving_ = false;
  QTimer* lodIdle_ = nullptr;
};

}  // namespace harley::ui
