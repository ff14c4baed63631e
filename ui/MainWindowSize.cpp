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
#include "panels/SettingsBinding.h"
#include "panels/SizePanel.h"
#include "render/MeshView.h"
#include "size/BuildSizeField.h"
#include "size/EdgeSizeRatios.h"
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
  // The colouring by size draws the field built from the size settings over the document's domain: built
  // when that colouring is chosen, and again when the parts or the document's curves change (meanwhile,
  // while another colouring is shown, none is kept).
  const auto rebuild = [this] {
    display_->setSizeField(display_->colourBy().kind == ColourBy::Kind::Size ? sizeFieldForView() : nullptr);
  };
  connect(display_, &DisplaySettings::colourByChanged, this, [rebuild](const ColourBy& c) {
    if (c.kind == ColourBy::Kind::Size && !c.sizeField) rebuild();
  });
  // The view takes its colouring from the Display panel, whose choice names no field: the store's field
  // goes to the view from here, after the panel's.
  connect(display_, &DisplaySettings::colourByChanged, view_, [this] {
    if (display_->colourBy().kind == ColourBy::Kind::Size) view_->setColourBy(display_->colourBy());
  });
  connect(&document_, &Document::replaced, this, [this, rebuild] {
    ++sizeFieldEpoch_;  // other curves: the field is built again
    rebuild();
    updateSizeStatistics();
  });
  connect(settings_, &OperationSettings::sizeChanged, this, [this, rebuild] {
    rebuild();
    updateSizeStatistics();
  });
  connect(&document_, &Document::changed, this, &MainWindow::updateSizeStatistics);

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

std::shared_ptr<const SizeField> MainWindow::sizeFieldForView() {
  const SizeSpec& spec = settings_->size().spec;
  if (!document_.hasMesh() || document_.domain().curves.empty() || spec.empty()) {
    sizePanel_->setFieldNote(tr("h is shown on a domain's mesh once the size field has parts"));
    return nullptr;
  }
  const std::string key = sizeFieldText(spec) + "@" + std::to_string(sizeFieldEpoch_);
  if (key != sizeFieldKey_) {
    sizeFieldKey_ = key;
    sizeFieldShown_.reset();
    try {
      std::shared_ptr<const GradedSizeField> field = buildSizeField(spec, document_.domain());
      sizeFieldNote_ =
          tr("h from %1 to %2 (grading %3)").arg(field->smallest()).arg(field->largest()).arg(field->ratio());
      sizeFieldShown_ = field;
    } catch (const std::exception& e) {  // ImpossibleRequest (a part), InputError (a region's point)
      sizeFieldNote_ = QString::fromStdString(e.what());
    }
  }
  sizePanel_->setFieldNote(sizeFieldNote_);
  return sizeFieldShown_;
}

void MainWindow::updateSizeStatistics() {
  const std::shared_ptr<const SizeField> field = sizeFieldForView();
  if (!field) {
    sizePanel_->showStatistics(nullptr);
    return;
  }
  const EdgeSizeRatios ratios = edgeSizeRatios(document_.domain().mesh, *field);
  sizePanel_->showStatistics(&ratios);
}

}  // namespace harley::ui
