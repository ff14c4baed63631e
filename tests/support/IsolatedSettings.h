#pragma once
// Settings and standard paths of a test program's own, never the user's: QSettings (the studio's recent
// files, dialog folders, window layout, autosave interval) and QStandardPaths (autosave's recovery folder)
// of the test and of every program it starts write under a temporary folder that goes with the test.
#include <QString>
#include <QTemporaryDir>

namespace harley::test {

/// Points XDG_CONFIG_HOME, XDG_DATA_HOME and XDG_CACHE_HOME at subfolders ("config", "data", "cache") of a
/// fresh temporary folder for the object's life; the programs the test starts inherit them. Make it before
/// the QApplication and before any QSettings or QStandardPaths call: Qt reads the folders once. The folder
/// is removed when the object goes.
class IsolatedSettings {
 public:
  IsolatedSettings();
  IsolatedSettings(const IsolatedSettings&) = delete;
  IsolatedSettings& operator=(const IsolatedSettings&) = delete;

  /// The temporary folder (absolute, no trailing slash).
  QString root() const { return dir_.path(); }
  /// Where QSettings' user files go: root() + "/config".
  QString configFolder() const { return root() + "/config"; }

 private:
  QTemporaryDir dir_;
};

}  // namespace harley::test
