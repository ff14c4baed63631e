#pragma once
/// \file SizePanel.h
/// The size field's parts (issue 19) as a list: one row per part, written as a line of the size-field file
/// (`attractor curve:2:0.01:0.1:0.5:2`, `size-max 0.5`, `grading 1.2`), each edited in place (double click)
/// and switched on or off by its box; a line to add a part (Add runs it as the command of its first word,
/// which takes harley's value text), Remove for the selected rows, Open and Save (the size-field file
/// commands), Refine to size (`refine-size`) and Show h (the field drawn in the view as a colour map with
/// contours); under them, how the mesh follows the field (the share of its edges within [0.7, 1.4] of h at
/// their midpoint, and the histogram of length / h). The rows show the window's SizeSettings
/// (model/SizeSettings.h): showSettings sets them, and an edit, a switch or a removal emits settingsEdited
/// with the parts they describe; a row that does not parse is refused with the reason shown and the rows as
/// they were.

#include <QWidget>

#include "model/SizeSettings.h"
#include "size/EdgeSizeRatios.h"

class QCheckBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QPushButton;

namespace harley::ui {

class HistogramWidget;

/// The bins of the histogram of length / h: their lower ends, the window [0.7, 1.4] split in four.
inline constexpr double kSizeRatioBins[] = {0.0, 0.5, 0.7, 0.875, 1.05, 1.225, 1.4, 2.0};
/// The count of each bin of kSizeRatioBins (a ratio of exactly 1.4 in the window's last bin, as the window
/// is closed; above the last lower end, the last bin).
std::vector<std::size_t> sizeRatioCounts(const std::vector<double>& ratios);
/// "97.5% of the 60515 edges within [0.7, 1.4] of h at their midpoint": the panel's line, and the first of
/// size-statistics.
QString sizeShareText(const EdgeSizeRatios& ratios);
/// "length / h: [0, 0.5) 12, [0.5, 0.7) 40, ..., [2, ...) 3": the histogram's bins and counts as one line
/// (size-statistics).
QString sizeHistogramText(const EdgeSizeRatios& ratios);

class SizePanel : public QWidget {
  Q_OBJECT
 public:
  explicit SizePanel(QWidget* parent = nullptr);

  void showSettings(const SizeSettings& s);
  /// The line typed to add a part (`attractor curve:2:...`).
  QString partLine() const;
  void clearPartLine();
  /// Whether Show h is checked.
  bool fieldShown() const;
  /// Why a row or a part was refused (empty: none).
  void setMessage(const QString& text);
  /// What the field built from the parts is (its smallest and largest h), or why there is none.
  void setFieldNote(const QString& text);
  /// The mesh's edges against the field: the share within [0.7, 1.4] of h and the histogram of length / h
  /// (null: no mesh or no field, nothing shown).
  void showStatistics(const EdgeSizeRatios* ratios);
  /// The statistics are being computed (off the GUI thread): says so until showStatistics().
  void showStatisticsPending();
  const HistogramWidget* histogram() const { return histogram_; }
  QString shareText() const;

 signals:
  void settingsEdited(const harley::ui::SizeSettings& settings);
  void addRequested();
  void openRequested();
  void saveRequested();
  void refineRequested();
  void showFieldToggled(bool on);

 private:
  void rowsEdited();
  void refuse(const QString& why);
  void removeSelected();

  QListWidget* parts_;
  QLineEdit* line_;
  QCheckBox* showField_;
  QLabel* message_;
  QLabel* fieldNote_;
  QLabel* share_;
  HistogramWidget* histogram_;
  SizeSettings shown_;
  bool showing_ = false;  ///< showSettings is filling the rows: no settingsEdited
};

}  // namespace harley::ui
