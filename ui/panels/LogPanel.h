#pragma once
/// \file LogPanel.h
/// The session's log: every message the studio gives (status-bar messages, job outcomes, cancellations) and
/// every error (those shown in dialogs too), each with the time it was given, kept for the whole session in
/// a dock the View menu shows and hides.

#include <QString>
#include <QWidget>

class QPlainTextEdit;
class QPushButton;

namespace harley::ui {

class LogPanel : public QWidget {
  Q_OBJECT
 public:
  enum class Level { Message, Error };

  explicit LogPanel(QWidget* parent = nullptr);

  /// Appends one entry, stamped with the current time ("hh:mm:ss"); errors are marked so.
  void add(Level level, const QString& text);
  /// The entries so far, one a line, as shown.
  QString text() const;
  int entryCount() const { return entries_; }

 private:
  QPlainTextEdit* view_;
  QPushButton* copy_;
  int entries_ = 0;
};

}  // namespace harley::ui
