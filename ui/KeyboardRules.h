#pragma once
/// \file KeyboardRules.h
/// The window's keyboard rules (docs/user-guide.md, "The keyboard"), in one place:
/// * Undo (Ctrl+Z) and redo (Ctrl+Y, Ctrl+Shift+Z) are the window's whatever has the focus: a text field
///   (the console, a number box) does not keep them for its own text.
/// * The single-key shortcuts (F, the tools' S I D M W B L, the box zoom's Z) are QAction shortcuts: they act
///   when the focus is not in a text field, which takes printable keys as text (Qt's own rule, kept).
/// * On the view, keys typed as a word (a printable key less than kWordGapMs after the one before, with no
///   click between) are text, not shortcuts: the tool and the box zoom go back to what they were before the
///   word's first key, and the word goes to the console's line, which takes the focus, so the rest of it is
///   typed there. A key alone stays its shortcut.
/// (Esc in the console gives the focus back to the view: ConsolePanel::leaveRequested.)

#include <QElapsedTimer>
#include <QKeySequence>
#include <QObject>
#include <QString>
#include <functional>

class QMainWindow;
class QKeyEvent;

namespace harley::ui {

class ConsolePanel;
class EditToolbar;
class MeshView;

class KeyboardRules : public QObject {
  Q_OBJECT
 public:
  /// Keys closer together than this are typing.
  static constexpr qint64 kWordGapMs = 400;

  /// `showConsole` makes the console's dock visible (the typed word goes there).
  KeyboardRules(QMainWindow* window, MeshView* view, EditToolbar* editing, ConsolePanel* console,
                std::function<void()> showConsole);
  ~KeyboardRules() override;

  /// The undo and redo shortcuts, for the Edit menu's actions.
  static QList<QKeySequence> undoKeys();
  static QList<QKeySequence> redoKeys();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  /// Whether a key now, on the view, continues a word begun by an earlier key.
  bool continuesWord() const;
  /// The key `event` begins a word: what its shortcut may change is remembered.
  void beginWord(const QKeyEvent* event);
  /// The word goes to the console (with `event`'s key), the tool and box zoom back to what they were.
  void moveWordToConsole(const QKeyEvent* event);

  QMainWindow* window_;
  MeshView* view_;
  EditToolbar* editing_;
  ConsolePanel* console_;
  std::function<void()> showConsole_;
  QString word_;           ///< the keys typed on the view so far, when they may be a word
  QElapsedTimer lastKey_;  ///< since the word's last key
  int toolBefore_ = 0;     ///< EditToolbar::Tool before the word's first key
  bool boxZoomBefore_ = false;
  bool typing_ = false;  ///< the key being pressed was taken as text (its override accepted)
};

}  // namespace harley::ui
