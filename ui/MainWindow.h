#pragma once
/// \file MainWindow.h
/// The studio's main window: the mesh view in the centre, the panels docked round it (Input, Triangulate,
/// Quality, Display, Refinement, Smoothing, Adapt, Partition, Properties, Log, Console), menus, a status bar
/// and recent files. Menu items, panel buttons, the console and batch mode run commands of the window's
/// CommandRegistry (commands/); a command that changes the mesh starts its operation here: the request is
/// checked, the work runs in an EngineJob through the operation's function of model/MeshOperations.h (the
/// engine's pipeline, shared with `harley`), returns that operation's own outcome type, and its handler
/// enters the result into the document as one undoable step.

#include <QMainWindow>
#include <QSize>
#include <QStringList>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "model/Document.h"
#include "model/EditController.h"
#include "model/EngineJob.h"
#include "model/ExportPlan.h"
#include "model/OpenFile.h"
#include "model/UnsavedChanges.h"
#include "size/SizeField.h"
#include "triangulate/Triangulation.h"

class QAction;
class QDockWidget;
class QImage;
class QLabel;
class QMenu;

namespace harley::pipeline {
struct PartitionRequest;
}

namespace harley::ui {

class AdaptPanel;
class CommandRegistry;
struct CommandResult;
class ConsolePanel;
class DisplayPanel;
class DisplaySettings;
class EditToolbar;
class InputPanel;
class LayerPanel;
class JobProgress;
class LogPanel;
class MeshView;
class OperationSettings;
class PartitionOverlay;
class PartitionPanel;
class SizeFieldTask;
class SizeStatisticsTask;
class SizePanel;
class QualityPanel;
class RefinementPanel;
class SmoothingPanel;
class TriangulatePanel;

using pipeline::PartitionRequest;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Document* document() { return &document_; }
  MeshView* view() { return view_; }
  EngineJob* job() { return job_; }
  InputPanel* inputPanel() { return inputPanel_; }
  TriangulatePanel* triangulatePanel() { return triangulatePanel_; }
  QualityPanel* qualityPanel() { return qualityPanel_; }
  DisplayPanel* displayPanel() { return displayPanel_; }
  RefinementPanel* refinementPanel() { return refinementPanel_; }
  SmoothingPanel* smoothingPanel() { return smoothingPanel_; }
  AdaptPanel* adaptPanel() { return adaptPanel_; }
  PartitionPanel* partitionPanel() { return partitionPanel_; }
  LayerPanel* layerPanel() { return layerPanel_; }
  /// The size field the view and the Size panel show, built on a worker (MainWindowSize.cpp).
  SizeFieldTask* sizeFieldTask() { return sizeFieldTask_; }
  /// The Size panel's statistics of the mesh against that field, computed on a worker.
  SizeStatisticsTask* sizeStatisticsTask() { return sizeStatisticsTask_; }
  PartitionOverlay* partitionOverlay() { return partitionOverlay_.get(); }
  /// Each operation's settings (model/OperationSettings.h): the panels show and edit them, the commands
  /// take their defaults from them and write their arguments into them, the operations read them.
  OperationSettings* operationSettings() { return settings_; }
  LogPanel* logPanel() { return logPanel_; }
  /// The editing tools, their controller and the Properties panel (tools/EditToolbar.h).
  EditToolbar* editing() { return editing_; }
  ConsolePanel* consolePanel() { return consolePanel_; }
  QAction* openSolutionAction() { return openSolutionAction_; }
  /// The exports' progress in the status bar (they run as jobs).
  JobProgress* exportProgress() { return exportProgress_; }
  /// The command language (commands/CommandRegistry.h): every action below is a command there.
  CommandRegistry* commands() { return commands_; }
  /// Runs a command as a menu item or a button does: a failure is reported as reportError does (a dialog,
  /// or standard error in batch mode), the output goes to the status bar.
  void runCommand(const QString& name, const QStringList& arguments = {});
  /// The same, waiting for a job the command starts; true when it succeeded.
  bool runCommandToEnd(const QString& name, const QStringList& arguments = {});

  /// While one lives, what the window would report (a dialog, or standard error in batch mode) is collected
  /// here instead (the newest capture takes it): a command returns it in its result. A job started while one
  /// lives leaves its failure to whoever started it (the command's result), too.
  class ReportCapture {
   public:
    explicit ReportCapture(MainWindow& window);
    ~ReportCapture();
    ReportCapture(const ReportCapture&) = delete;
    ReportCapture& operator=(const ReportCapture&) = delete;
    QString text() const { return messages_.join('\n'); }

   private:
    MainWindow& window_;
    QStringList messages_;
  };

  /// When set, errors go to standard error instead of dialogs and quitting never asks (batch mode).
  void setBatchMode(bool batch) { batch_ = batch; }
  /// Puts an action of the session's (the autosave interval) into the File menu, above Quit.
  void addFileMenuAction(QAction* action);

  /// Opens a point/curve file or a grid file (chosen by content: a grid's first record has four counts),
  /// reading it on the GUI thread (for tests, dropped files and the autosave's recovery). Returns the
  /// error message (as the CLI prints it), or an empty string on success; on failure the document is
  /// unchanged.
  QString openFile(const QString& path);
  /// The same as a job (the `open` command, so the dialogs, recent files and a dropped file): the file is
  /// read off the GUI thread with its progress in the Input panel, and Esc cancels; the document is
  /// replaced only when the file was read completely. False while a job runs.
  bool startOpen(const QString& path);
  /// Whether the document may be replaced now that a file is to be opened: the one decision of every way
  /// of opening (the dialogs, Open recent, dropped files, and the `open` command of the console and of
  /// commands files). With unexported changes, `rule` Ask puts the question of model/UnsavedChanges (Export,
  /// Discard or Cancel; batch mode never asks and goes on), Keep keeps them (a script), Discard drops them.
  ChangesVerdict mayReplaceDocument(ChangesRule rule);
  /// Opens a solution file for the grid that is open (as read: mesh vertex i is grid point i). One undo
  /// step. Returns the error message (file and record, or the point whose values are impossible), or an
  /// empty string; on failure the document is unchanged. Read on the GUI thread (several dropped files).
  QString openSolution(const QString& path);
  /// The same as a job (the `open-solution` command, so File > Open solution): read and checked off the GUI
  /// thread with its progress in the Input panel, Esc cancels. False while a job runs or when it is refused
  /// (reported).
  bool startOpenSolution(const QString& path);
  /// Opens files dropped on the window: grids and point files first, then solutions; each is told apart by
  /// its content (fileKind). Returns the error messages, one per line (empty when all opened).
  QString openFiles(const QStringList& paths);
  /// Tells a grid (four counts on its first record), a binary solution (a 4-byte record marker first) and
  /// an ASCII solution (the solution reader takes it) from a point file (anything else).
  static FileKind fileKind(const QString& path);

  /// Starts triangulating the document's input with the triangulate settings, or the given criterion
  /// (which the settings then keep).
  bool startTriangulation();
  bool startTriangulation(SwapCriterion criterion);
  /// Starts Steiner refinement of the current domain mesh with the refine settings, and with `toSize` to
  /// the size settings' field too (the refine settings' target and cell limit then optional, as harley's).
  bool startRefinement(bool toSize = false);
  /// Starts growing the layer settings' boundary layer on the current domain mesh (the size settings'
  /// field, when it has parts, as the outer size): one undo step. Refused (false, reported) without a
  /// domain, with a flow solution (whose values no layer point would have), or with a layer grown already.
  /// In MainWindowLayers.cpp.
  bool startLayers();
  /// Starts smoothing the current mesh with the smooth settings.
  bool startSmoothing();
  /// Starts one adaptation cycle on the current mesh and solution with the adapt settings.
  bool startAdaptation();
  /// The next cycle on an adaptation's result, its cell limit grown by the last cycle's factor (the adapt
  /// settings keep the new limit).
  bool startAdaptAgain();
  /// Starts partitioning the current mesh (manual Case 5) with `request` (the partition settings keep it),
  /// or with the settings' own: one undo step that keeps the cells and restores the previous parts. Refuses
  /// (false, with the reason reported) without a mesh, for a dimension outside 0..12 or more parts than
  /// cells; false while a job runs. In MainWindowPartition.cpp.
  bool startPartition(const PartitionRequest& request);
  bool startPartition();
  /// What an export would write, prepared on the GUI thread from the document as it is now (the writing
  /// itself may then run anywhere). In MainWindowExport.cpp.
  ExportPlan planExport(ExportKind kind, const QString& path);
  /// Writes an export now, on the GUI thread; returns the error message or an empty string.
  QString exportNow(ExportKind kind, const QString& path);
  /// Writes an export as a job (the export commands, so the menus and dialogs): off the GUI thread, its
  /// progress in the status bar, Esc cancels (nothing is left at the path). False, with the reason
  /// reported, when there is nothing to export; false while a job runs.
  bool startExport(ExportKind kind, const QString& path);
  /// Exports now (exportNow); each returns the error message or an empty string. The partition's (part
  /// file, schedule, .vtu with the parts, .pvtu with a piece per part) need a partition.
  QString exportPartFile(const QString& path);
  QString exportSchedule(const QString& path);
  QString exportPartitionedVtu(const QString& path);
  QString exportPvtu(const QString& path);
  QString exportGrid(const QString& path);
  /// The solution in the order of the grid exportGrid writes, in the encoding it was read in.
  QString exportSolution(const QString& path);
  QString exportVtu(const QString& path);
  /// The mesh view as a PNG image; with `size`, drawn at that many pixels showing (at least) what the view
  /// shows, centred where it is (the camera and the view's size are restored after).
  QString exportPng(const QString& path, std::optional<QSize> size = std::nullopt);

  /// What the view shows (the display toggles, the colouring, the contours, the worst cells' outline): the
  /// commands set it, the Display and Quality panels and the View menu follow it (model/DisplaySettings.h).
  DisplaySettings* displaySettings() { return display_; }
  /// Runs a prepared region edit (EditController::prepareRegionEdit) as a job with the Refinement panel's
  /// progress (`refine`) or the Smoothing panel's; `applied` receives the editor's result when its step is
  /// entered into the document (the refine-region and smooth-region commands). False while a job runs.
  bool startRegionEdit(bool refine, std::function<RegionEditOutcome(ProgressObserver&)> work,
                       std::function<void(const EditResult&)> applied);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildActions();
  /// Enters the panels' buttons in the command binding table.
  void nameButtonCommands();
  void buildDocks();
  /// Binds each operation's panel to its settings (panels/SettingsBinding.h).
  void bindSettings();
  /// The Partition panel's dock and wiring, and its File menu entries (MainWindowPartition.cpp).
  void buildPartition();
  /// The Size panel's dock and wiring; in MainWindowSize.cpp.
  void buildSizePanel();
  /// The Boundary layer panel's dock and wiring (its walls picked in the view too); in MainWindowLayers.cpp.
  void buildLayerPanel();
  /// Asks sizeFieldTask_ for the size settings' field over the document's curves (a mesh's, or the input's
  /// before triangulation), when the view colours by size or a mesh has statistics to show; else clears it.
  void requestSizeField();
  /// Asks sizeStatisticsTask_ for the Size panel's statistics of the mesh against that field (or clears
  /// them); the panel shows them when they arrive.
  void updateSizeStatistics();
  void buildPartitionExports(QMenu* file);
  /// Shows the document's partition in the panels and the overlay (on every document change).
  void showPartition();
  void openPointsDialog();
  void openGridDialog();
  void openSolutionDialog();
  /// Asks where to export (the input's name with `extension` suggested) and exports; true when written.
  /// Asks where to export (the input's name with `extension` suggested) and runs the export `command` on
  /// the file; true when written.
  bool exportDialog(const QString& title, const QString& filter, const QString& extension,
                    const QString& command);
  /// A command's end as a menu item shows it: an error reported, the output in the status bar and log.
  void showCommandResult(const QString& title, const CommandResult& result);
  bool exportGridDialog();
  /// Why `what` cannot be done now (a job is running), or an empty string.
  QString busyRefusal(const QString& what) const;
  /// Whether `command` would be refused now (CommandRegistry::refusalNow); the refusal is shown then.
  bool refusedNow(const QString& command);
  /// Export, Discard or Cancel before the mesh would be lost (never asks in batch mode): true to go on.
  bool mayLoseMesh(const QString& question);
  /// Opening files as the user asks (dialogs, recent files, drag and drop): refused while a job runs,
  /// asking before an unexported mesh is lost (one file: the `open` command asks), errors reported.
  void openFromUser(const QStringList& paths);
  /// The command opening `paths` as the user asked: `open` for one file that is not a solution, `drop`
  /// otherwise.
  static QString openCommandFor(const QStringList& paths);
  /// The view drawn at `size` pixels (exportPng).
  QImage grabViewAt(const QSize& size);
  /// A new document: every panel's progress, the pass tables and plots, and the pick label cleared.
  void resetPanels();
  /// Enters a file read completely into the document (replacing it), as a recent file.
  void installOpened(OpenOutcome& opened);
  /// Why no solution can be opened now (busy, no grid as read), or empty.
  QString solutionRefusal(const QString& path) const;
  /// Enters a solution read completely into the document (one undo step), as a recent file.
  void installSolution(SolutionOutcome& opened);
  void addRecentFile(const QString& path);
  void refreshRecentMenu();
  void reportError(const QString& title, const QString& message);
  /// reportError's showing without its log entry (a command's end is logged when it finishes).
  void presentError(const QString& title, const QString& message);
  /// Every command's end in the log, whoever ran it: its line and its output, or its whole reason.
  void logCommand(const QString& text, const CommandResult& result);
  /// A message for the status bar, kept in the log too.
  void inform(const QString& message);
  void onDocumentChanged();
  /// The file name and a star when there are unsaved changes.
  void updateTitle();
  /// Enters a new mesh into the document as one undo step and says so in the status bar.
  void commitMesh(DocumentCopy& result, const QString& title);
  void setBusy(bool busy);
  bool refuse(const QString& title, const QString& why);
  /// Runs `work` as the job `title`: busy while it runs, its progress in `progress` (the starting panel's,
  /// finished with a closing word when it ends), `done` with its outcome only if the document is still the
  /// one it started from (else the result is dropped with a message), errors reported (after `onFailure`,
  /// for what the operation itself shows), a cancellation said in the status bar and the log.
  template <class Outcome>
  bool runJob(const QString& title, JobProgress* progress, std::function<Outcome(ProgressObserver&)> work,
              std::function<void(Outcome&)> done, std::function<void(const JobFailure&)> onFailure = {});

  Document document_;
  OperationSettings* settings_ = nullptr;
  DisplaySettings* display_ = nullptr;
  MeshView* view_ = nullptr;
  EngineJob* job_ = nullptr;
  InputPanel* inputPanel_ = nullptr;
  TriangulatePanel* triangulatePanel_ = nullptr;
  QualityPanel* qualityPanel_ = nullptr;
  DisplayPanel* displayPanel_ = nullptr;
  RefinementPanel* refinementPanel_ = nullptr;
  SmoothingPanel* smoothingPanel_ = nullptr;
  AdaptPanel* adaptPanel_ = nullptr;
  PartitionPanel* partitionPanel_ = nullptr;
  SizePanel* sizePanel_ = nullptr;
  LayerPanel* layerPanel_ = nullptr;
  SizeFieldTask* sizeFieldTask_ = nullptr;
  SizeStatisticsTask* sizeStatisticsTask_ = nullptr;
  /// One more at each replace (other curves: the field is built again; refinement keeps the curves).
  quint64 sizeFieldEpoch_ = 0;
  std::unique_ptr<PartitionOverlay> partitionOverlay_;
  std::vector<QAction*> partitionExportActions_;
  LogPanel* logPanel_ = nullptr;
  EditToolbar* editing_ = nullptr;
  ConsolePanel* consolePanel_ = nullptr;
  QDockWidget* consoleDock_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* fileMenu_ = nullptr;
  QAction* quitAction_ = nullptr;
  QLabel* pickLabel_ = nullptr;
  QAction* openSolutionAction_ = nullptr;
  QAction* exportGridAction_ = nullptr;
  QAction* exportSolutionAction_ = nullptr;
  QAction* exportVtuAction_ = nullptr;
  JobProgress* exportProgress_ = nullptr;
  CommandRegistry* commands_ = nullptr;
  std::vector<QStringList*> captures_;  ///< the live ReportCaptures, oldest first
  bool batch_ = false;
  JobProgress* jobProgress_ = nullptr;  ///< the progress of the panel whose job is running
};

}  // namespace harley::ui
