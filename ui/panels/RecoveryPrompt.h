#pragma once
/// \file RecoveryPrompt.h
/// At start: offers the newest recovery of a session that did not end cleanly (Autosave::findRecoveries)
/// in a question box with Restore, Discard and Later. Restore enters it into the window's document as one
/// undoable change that is not exported (the title has its star; undo gives the empty document back) and
/// sets the window's operation settings to the ones it was written with,
/// Discard deletes it, Later keeps it for the next start.

#include <QString>

namespace harley::ui {

class MainWindow;

enum class RecoveryChoice { None, Restored, Discarded, Kept, Failed };

/// Offers the newest recovery under `root` (Autosave::recoveryRoot() when empty). None when there is none;
/// Failed when Restore was chosen but the files cannot be read (the error is shown; the files are kept).
RecoveryChoice offerRecovery(MainWindow& window, const QString& root = {});

}  // namespace harley::ui
