#pragma once
// What an interactive session of the studio adds to the window (a batch run with --quit has none of it):
// the window's layout and the operations' settings restored from the settings file and stored at the end,
// the document (with the operations' settings) autosaved every
// settings::autosaveMinutes() minutes (ui/model/Autosave.h), the autosave of a session that did not end
// cleanly offered back (ui/panels/RecoveryPrompt.h), and a clean end that removes this session's autosave.
#include "model/Autosave.h"

namespace harley::ui {

class MainWindow;

class InteractiveSession {
 public:
  /// Restores the window's geometry and dock layout and starts the autosave; call before showing it.
  explicit InteractiveSession(MainWindow& window);
  /// Offers the newest recovery left by a session that did not end cleanly (on a shown window).
  void offerRecovery();
  /// Runs the event loop; at its end stores the layout and ends the session cleanly. Returns exec()'s code.
  int run();

 private:
  /// File > Autosave interval…: asks for the minutes, stores them and applies them at once.
  void askInterval();

  MainWindow& window_;
  Autosave autosave_;
};

}  // namespace harley::ui
