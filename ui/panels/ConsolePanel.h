#pragma once
/// \file ConsolePanel.h
/// The command console: a line where the user types commands of the command language (help lists them),
/// with a history (Up and Down), and a view of every command the studio runs, whoever ran it (the console,
/// a menu, a button), with its output and errors. An error of a line typed here is `COMMAND: message`
/// (the line is the one just typed: no number), in red; one of a commands file's line keeps its
/// `FILE:LINE: COMMAND: message`; a Cancel the user chose (CommandRefusal::Cancelled) is a plain line,
/// not an error. Esc in the line asks to give the focus back (leaveRequested; the window gives it to the
/// view), and cancels nothing.

#include <QStringList>
#include <QWidget>

class QLineEdit;
class QPlainTextEdit;

namespace harley::ui {

class CommandRegistry;
struct CommandResult;

class ConsolePanel : public QWidget {
  Q_OBJECT
 public:
  explicit ConsolePanel(CommandRegistry* registry, QWidget* parent = nullptr);

  QLineEdit* input() const { return input_; }
  /// Everything the output view shows, as text.
  QString transcript() const;
  const QStringList& history() const { return history_; }

 signals:
  /// The Save history button: the window asks for a file and runs save-history.
  void saveHistoryRequested();
  /// Esc was pressed in the line.
  void leaveRequested();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void submit();
  void append(const QString& text, const QString& colour = {});
  void onStarted(const QString& text, const QString& where);
  void onFinished(const QString& text, const QString& where, const CommandResult& result);

  CommandRegistry* registry_;
  QLineEdit* input_;
  QPlainTextEdit* output_;
  QStringList history_;
  int historyIndex_ = 0;  ///< == history_.size() when not browsing
  int lineNumber_ = 0;    ///< the console's own lines, counted from 1
  QStringList ownLines_;  ///< the `where` of the console's lines still running
};

}  // namespace harley::ui
