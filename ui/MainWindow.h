#pragma once
/// \file MainWindow.h
/// The studio's main window: the mesh view in the centre, the Input, Triangulate and Quality panels docked
/// round it, menus, a status bar and recent files. Each operation is a small slot bound to its action; the
/// engine work runs in an EngineJob and enters the document as one undoable command.

#include <QMainWindow>
#include <QStringList>

#include "model/Document.h"
#include "triangulate/Triangulation.h"

class QAction;
class QLabel;
class QMenu;

namespace harley::ui {

class EngineJob;
class InputPanel;
class MeshView;
class QualityPanel;
class RefinementPanel;
class SmoothingPanel;
class TriangulatePanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Document* document() { return &document_; }
  MeshView* view() { return view_; }
  EngineJob* job() { return job_; }
  TriangulatePanel* triangulatePanel() { return triangulatePanel_; }
  QualityPanel* qualityPanel() { return qualityPanel_; }
  RefinementPanel* refinementPanel() { return refinementPanel_; }
  SmoothingPanel* smoothingPanel() { return smoothingPanel_; }

  /// When set, errors go to standard error instead of dialogs and quitting never asks (batch mode).
  void setBatchMode(bool batch) { batch_ = batch; }

  /// Opens a point/curve file or a grid file (chosen by content: a grid's first record has four counts).
  /// Returns the error message (as the CLI prints it), or an empty string on success; on failure the
  /// document is unchanged.
  QString openFile(const QString& path);
  /// Starts triangulating the document's input with the panel's choices, or the given criterion.
  bool startTriangulation();
  bool startTriangulation(SwapCriterion criterion);
  /// Starts Steiner refinement of the current domain mesh with the Refinement panel's settings.
  bool startRefinement();
  /// Starts smoothing the current mesh with the Smoothing panel's settings.
  bool startSmoothing();
  /// Exports; each returns the error message or an empty string.
  QString exportGrid(const QString& path);
  QString exportVtu(const QString& path);
  QString exportPng(const QString& path);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildActions();
  void buildDocks();
  void openPointsDialog();
  void openGridDialog();
  void exportDialog(const QString& title, const QString& filter,
                    QString (MainWindow::*exporter)(const QString&));
  void addRecentFile(const QString& path);
  void refreshRecentMenu();
  void reportError(const QString& title, const QString& message);
  void onDocumentChanged();
  void onJobFinished(const QString& title, const MeshSnapshot& result);
  void setBusy(bool busy);
  bool refuse(const QString& title, const QString& why);

  Document document_;
  MeshView* view_ = nullptr;
  EngineJob* job_ = nullptr;
  InputPanel* inputPanel_ = nullptr;
  TriangulatePanel* triangulatePanel_ = nullptr;
  QualityPanel* qualityPanel_ = nullptr;
  RefinementPanel* refinementPanel_ = nullptr;
  SmoothingPanel* smoothingPanel_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QLabel* pickLabel_ = nullptr;
  QAction* exportGridAction_ = nullptr;
  QAction* exportVtuAction_ = nullptr;
  bool batch_ = false;
};

}  // namespace harley::ui
