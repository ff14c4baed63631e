#pragma once
/// \file AboutDialog.h
/// Help > About HARLEY Studio: the icon, the version (CMake's project version), the versions of Qt and VTK
/// it runs with, and the licences of the libraries and data it uses (resources/licences/THIRD-PARTY.md).

#include <QDialog>

class QLabel;
class QTextBrowser;

namespace harley::ui {

class AboutDialog : public QDialog {
  Q_OBJECT
 public:
  explicit AboutDialog(QWidget* parent = nullptr);

  /// The line naming the product and its version ("HARLEY Studio 0.1.0").
  QLabel* versionLabel() const { return versionLabel_; }
  QTextBrowser* licences() const { return licences_; }

 private:
  QLabel* versionLabel_ = nullptr;
  QTextBrowser* licences_ = nullptr;
};

}  // namespace harley::ui
