#include "panels/ConsolePanel.h"

#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>

#include "commands/CommandRegistry.h"

namespace harley::ui {

ConsolePanel::ConsolePanel(CommandRegistry* registry, QWidget* parent)
    : QWidget(parent), registry_(registry) {
  auto* layout = new QVBoxLayout(this);
  output_ = new QPlainTextEdit;
  output_->setObjectName("consoleOutput");
  output_->setReadOnly(true);
  output_->setMaximumBlockCount(5000);
  output_->setToolTip(
      tr("Every command the studio runs (typed here, or from a menu or button), its output "
         "and its errors"));
  input_ = new QLineEdit;
  input_->setObjectName("consoleInput");
  input_->setPlaceholderText(tr("Type a command (help lists them), then Enter"));
  input_->setToolTip(
      tr("A command of the command language, as in a --commands file; Up and Down recall "
         "earlier ones"));
  input_->installEventFilter(this);
  auto* save = new QPushButton(tr("Save history…"));
  save->setObjectName("saveHistory");
  save->setToolTip(
      tr("Write the session's commands (the menus' and buttons' too) as a commands file for "
         "harley-studio --commands (the save-history command)"));
  connect(save, &QPushButton::clicked, this, &ConsolePanel::saveHistoryRequested);
  auto* row = new QHBoxLayout;
  row->addWidget(input_, 1);
  row->addWidget(save);
  layout->addWidget(output_, 1);
  layout->addLayout(row);
  connect(input_, &QLineEdit::returnPressed, this, &ConsolePanel::submit);
  connect(registry_, &CommandRegistry::commandStarted, this, &ConsolePanel::onStarted);
  connect(registry_, &CommandRegistry::commandFinished, this, &ConsolePanel::onFinished);
}

QString ConsolePanel::transcript() const { return output_->toPlainText(); }

void ConsolePanel::append(const QString& text, const QString& colour) {
  if (colour.isEmpty()) {
    output_->appendPlainText(text);
    return;
  }
  output_->appendHtml(QStringLiteral("<span style=\"color:%1\">%2</span>")
                          .arg(colour, text.toHtmlEscaped().replace('\n', "<br>")));
}

void ConsolePanel::submit() {
  const QString text = input_->text();
  input_->clear();
  if (text.trimmed().isEmpty()) return;
  history_ << text;
  historyIndex_ = int(history_.size());
  ParsedCommand parsed = registry_->parse(text);
  // The console's lines have a `where` of their own (so the window's commands, which have none, are told
  // apart), which their messages do not show.
  parsed.where = tr("line %1").arg(++lineNumber_);
  parsed.source = CommandSource::Console;
  if (parsed.empty) {  // a comment
    append(text, "gray");
    return;
  }
  ownLines_ << parsed.where;
  registry_->run(parsed, [this](const CommandResult& result) {
    if (result.quit) window()->close();
  });
}

void ConsolePanel::onStarted(const QString& text, const QString& where) {
  // A command without a line of its own came from the window: a menu, a button, an editing tool.
  append((where.isEmpty() ? QStringLiteral("(window) ") : QString()) + "> " + text, "#1f4e99");
}

void ConsolePanel::onFinished(const QString& text, const QString& where, const CommandResult& result) {
  const bool typedHere = ownLines_.removeOne(where);
  if (result.failedNow()) {
    const QString name = text.section(' ', 0, 0, QString::SectionSkipEmpty);
    const QString place = where.isEmpty() || typedHere ? QString() : where + ": ";
    if (result.refusal == CommandRefusal::Cancelled)  // the user's own choice: said, not an error
      append(place + name + ": " + result.message);
    else
      append(place + name + ": " + result.message, "#b00020");
  } else if (!result.output.isEmpty()) {
    append(result.output);
  }
}

bool ConsolePanel::eventFilter(QObject* watched, QEvent* event) {
  // Esc is the line's (not the window's Cancel shortcut): it leaves the console.
  if (watched == input_ && event->type() == QEvent::ShortcutOverride &&
      static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
    event->accept();
    return true;
  }
  if (watched == input_ && event->type() == QEvent::KeyPress) {
    const int key = static_cast<QKeyEvent*>(event)->key();
    if (key == Qt::Key_Escape) {
      emit leaveRequested();
      return true;
    }
    if ((key == Qt::Key_Up || key == Qt::Key_Down) && !history_.isEmpty()) {
      historyIndex_ = std::clamp(historyIndex_ + (key == Qt::Key_Up ? -1 : 1), 0, int(history_.size()));
      input_->setText(historyIndex_ < history_.size() ? history_[historyIndex_] : QString());
      return true;
    }
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace harley::ui
