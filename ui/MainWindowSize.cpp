// MainWindow's size field (issue 19): the Size panel's dock, its binding to the size settings, and its
// buttons, which run the size commands (commands/SizeCommands.h). Apart from MainWindow.cpp so that file
// stays about the window as a whole.
#include <QAbstractButton>
#include <QDockWidget>
#include <QFileDialog>
#include <QScrollArea>

#include "MainWindow.h"
#include "commands/ActionBinding.h"
#include "commands/CommandLine.h"
#include "model/DisplaySettings.h"
#include "model/OperationSettings.h"
#include "model/Settings.h"
#include "model/SizeFieldTask.h"
#include "model/SizeStatisticsTask.h"
#include "panels/SettingsBinding.h"
#include "panels/SizePanel.h"
#include "render/MeshView.h"
#include "size/SizeSpecText.h"
#include "util/Errors.h"

namespace harley::ui {

void MainWindow::buildSizePanel() {
  sizePanel_ = new SizePanel;
  auto* scroll = new QScrollArea;
  scroll->setWidget(sizePanel_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* dock = new QDockWidget(tr("Size field"), this);
  dock->setObjectName("sizeDock");
  dock->setWidget(scroll);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  if (auto* refine = findChild<QDockWidget*>("refinementDock")) tabifyDockWidget(refine, dock);
  using S = OperationSettings;
  harley::ui::bindSettings(sizePanel_, settings_, &S::size, &S::setSize, &S::sizeChanged,
                           &SizePanel::settingsEdited);

  // Add runs the typed line as the command of its first word (size-max, attractor, ...).
  connect(sizePanel_, &SizePanel::addRequested, this, [this] {
    const LineWords words = splitCommandLine(sizePanel_->partLine());
    if (!words.error.isEmpty() || words.words.isEmpty()) {
      sizePanel_->setMessage(words.error.isEmpty() ? tr("Type a part first") : words.error);
      return;
    }
    if (runCommandToEnd(words.words.first(), words.words.mid(1))) {
      sizePanel_->clearPartLine();
      sizePanel_->setMessage({});
    }
  });
  connect(sizePanel_, &SizePanel::refineRequested, this, [this] { runCommand("refine-size"); });
  connect(sizePanel_, &SizePanel::openRequested, this, [this] {
    if (refusedNow("size-field")) return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a size field"),
                                                      settings::startFolder("size", document_.inputPath()),
                                                      tr("Size fields (*.size);;All files (*)"));
    settings::rememberFolder("size", path);
    if (!path.isEmpty()) runCommand("size-field", {path});
  });
  connect(sizePanel_, &SizePanel::saveRequested, this, [this] {
    if (refusedNow("save-size-field")) return;
    const QString path = QFileDialog::getSaveFileName(this, tr("Save the size field"),
                                                      settings::startFolder("size", document_.inputPath()),
                                                      tr("Size fields (*.size);;All files (*)"));
    settings::rememberFolder("size", path);
    if (!path.isEmpty()) runCommand("save-size-field", {path});
  });
  // Show h: the cells coloured by the size field, with contour lines.
  connect(sizePanel_, &SizePanel::showFieldToggled, this, [this](bool on) {
    runCommand("colour-by", {on ? "size" : "uniform"});
    if (on && !display_->contoursOn()) runCommand("contours", {"10"});
  });
  // The colouring by size and the statistics draw the field built from the size settings over the
  // document's curves, on a worker (model/SizeFieldTask.h): asked for again when the colouring, the parts
  // or the document change (a request for the field already built starts nothing), shown when it is ready.
  sizeFieldTask_ = new SizeFieldTask(this);
  connect(sizeFieldTask_, &SizeFieldTask::ready, this, [this] {
    sizePanel_->setFieldNote(sizeFieldTask_->note());
    display_->setSizeField(sizeFieldTask_->field());
    updateSizeStatistics();
  });
  // The statistics read the document's mesh on a worker: it stops before anything writes to the mesh,
  // and starts again when the write does not come (a refused edit: the panel says "Computing" till then).
  sizeStatisticsTask_ = new SizeStatisticsTask(this);
  connect(sizeStatisticsTask_, &SizeStatisticsTask::ready, this,
          [this] { sizePanel_->showStatistics(sizeStatisticsTask_->ratios()); });
  sizeStatisticsTask_->readsInPlace(document_, [this] { updateSizeStatistics(); });
  connect(display_, &DisplaySettings::colourByChanged, this, [this](const ColourBy& c) {
    if (c.kind == ColourBy::Kind::Size && !c.sizeField) requestSizeField();
  });
  // The view takes its colouring from the Display panel, whose choice names no field: the store's field
  // goes to the view from here, after the panel's.
  connect(display_, &DisplaySettings::colourByChanged, view_, [this] {
    if (display_->colourBy().kind == ColourBy::Kind::Size) view_->setColourBy(display_->colourBy());
  });
  connect(&document_, &Document::replaced, this, [this] {
    ++sizeFieldEpoch_;  // other curves: the field is built again
    requestSizeField();
  });
  connect(settings_, &OperationSettings::sizeChanged, this, &MainWindow::requestSizeField);
  connect(&document_, &Document::changed, this, [this] {
    requestSizeField();  // a first mesh: its curves' field (the statistics need one)
    updateSizeStatistics();
  });

  const struct {
    const char* button;
    const char* command;
    bool asks;
  } buttons[] = {{"sizeOpen", "size-field", true},
                 {"sizeSave", "save-size-field", true},
                 {"sizeRefine", "refine-size", false}};
  for (const auto& b : buttons)
    if (auto* button = sizePanel_->findChild<QAbstractButton*>(b.button))
      nameCommand(button, b.command, {}, b.asks);
  if (auto* add = sizePanel_->findChild<QAbstractButton*>("sizeAdd"))
    markNotACommand(add,
                    tr("runs the typed line as the command it names (size-max, attractor, size-disc, ...)"));
  if (auto* remove = sizePanel_->findChild<QAbstractButton*>("sizeRemove"))
    markNotACommand(remove, tr("removes the selected parts from the size settings, as editing a row does"));
}

void MainWindow::requestSizeField() {
  const SizeSpec& spec = settings_->size().spec;
  const bool mesh = document_.hasMesh();
  // The copy the worker builds from: the curves' points (a mesh's, else the input's).
  SizeFieldTask::Input input{spec, {}};
  if (mesh) {
    const Domain& d = document_.domain();
    for (const DomainCurve& c : d.curves) {
      input.curves.emplace_back();
      input.curves.back().reserve(c.vertices.size());
      for (VertexId v : c.vertices) input.curves.back().push_back(d.mesh.point(v));
    }
  } else {
    for (const InputCurve& c : document_.input().curves) input.curves.push_back(c.points);
  }
  // Wanted for the colouring by size, and for a mesh's statistics.
  const bool wanted = mesh || display_->colourBy().kind == ColourBy::Kind::Size;
  if (!wanted || input.curves.empty() || spec.empty()) {
    sizeFieldTask_->clear(tr("h is shown over a domain's curves once the size field has parts"));
    sizePanel_->setFieldNote(sizeFieldTask_->note());
    display_->setSizeField(nullptr);
    updateSizeStatistics();
    return;
  }
  const std::string key =
      sizeFieldText(spec) + "@" + std::to_string(sizeFieldEpoch_) + (mesh ? "@mesh" : "@input");
  sizeFieldTask_->request(std::move(input), key);
  sizePanel_->setFieldNote(sizeFieldTask_->note());
}

void MainWindow::updateSizeStatistics() {
  const std::shared_ptr<const GradedSizeField>& field = sizeFieldTask_->field();
  if (!field || !document_.hasMesh()) {
    sizeStatisticsTask_->finish();
    sizePanel_->showStatistics(nullptr);
    return;
  }
  sizePanel_->showStatisticsPending();
  sizeStatisticsTask_->request(&document_.domain().mesh, field);
}

}  // namespace harley::ui
