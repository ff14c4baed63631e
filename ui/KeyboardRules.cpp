#include "KeyboardRules.h"

#include <QApplication>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMainWindow>

#include "panels/ConsolePanel.h"
#include "render/MeshView.h"
#include "tools/EditToolbar.h"

namespace harley::ui {

namespace {

// A key that types text: printable, without Ctrl, Alt or Meta (Shift and the keypad are text too).
bool typesText(const QKeyEvent* event) {
  const Qt::KeyboardModifiers other = event->modifiers() & ~(Qt::ShiftModifier | Qt::KeypadModifier);
  return other == Qt::NoModifier && !event->text().isEmpty() && event->text().at(0).isPrint();
}

}  // namespace

KeyboardRules::KeyboardRules(QMainWindow* window, MeshView* view, EditToolbar* editing, ConsolePanel* console,
                             std::function<void()> showConsole)
    : QObject(window),
      window_(window),
      view_(view),
      editing_(editing),
      console_(console),
      showConsole_(std::move(showConsole)) {
  // Every widget of the window may have the focus when Ctrl+Z is pressed: the application's filter sees
  // the shortcut override before any of them does (and the view's events, once each).
  qApp->installEventFilter(this);
  connect(console_, &ConsolePanel::leaveRequested, view_,
          [this] { view_->setFocus(Qt::ShortcutFocusReason); });
}

KeyboardRules::~KeyboardRules() { qApp->removeEventFilter(this); }

QList<QKeySequence> KeyboardRules::undoKeys() { return {QKeySequence(Qt::CTRL | Qt::Key_Z)}; }

QList<QKeySequence> KeyboardRules::redoKeys() {
  return {QKeySequence(Qt::CTRL | Qt::Key_Y), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)};
}

bool KeyboardRules::eventFilter(QObject* watched, QEvent* event) {
  const QEvent::Type type = event->type();
  // Every key press is first offered to the focus widget as a shortcut override.
  if (type == QEvent::ShortcutOverride && watched->isWidgetType() &&
      static_cast<QWidget*>(watched)->window() == window_) {
    const auto* key = static_cast<QKeyEvent*>(event);
    const QKeySequence pressed(key->keyCombination());
    // Not the text field's: the override stays refused and the window's shortcut acts.
    if (undoKeys().contains(pressed) || redoKeys().contains(pressed)) return true;
    if (watched == view_ && typesText(key)) {
      if (continuesWord()) {
        typing_ = true;  // text, not a shortcut: the key press follows, below
        event->accept();
        return true;
      }
      beginWord(key);  // its shortcut (if it has one) acts
    }
    return false;
  }
  if (watched != view_) return false;
  if (type == QEvent::KeyPress && typing_) {
    typing_ = false;
    moveWordToConsole(static_cast<QKeyEvent*>(event));
    return true;
  }
  if (type == QEvent::MouseButtonPress || type == QEvent::Wheel || type == QEvent::FocusOut)
    word_.clear();  // a click between two keys: they are not one word
  return false;
}

bool KeyboardRules::continuesWord() const {
  return !word_.isEmpty() && lastKey_.isValid() && lastKey_.elapsed() < kWordGapMs;
}

void KeyboardRules::beginWord(const QKeyEvent* event) {
  word_ = event->text();
  toolBefore_ = int(editing_->tool());
  boxZoomBefore_ = view_->boxZoomArmed();
  lastKey_.start();
}

void KeyboardRules::moveWordToConsole(const QKeyEvent* event) {
  const QString text = word_ + event->text();
  word_.clear();
  if (editing_->tool() != EditToolbar::Tool(toolBefore_)) editing_->setTool(EditToolbar::Tool(toolBefore_));
  if (view_->boxZoomArmed() != boxZoomBefore_) view_->armBoxZoom(boxZoomBefore_);
  if (showConsole_) showConsole_();
  QLineEdit* line = console_->input();
  line->insert(text);
  line->setFocus(Qt::OtherFocusReason);
}

}  // namespace harley::ui
