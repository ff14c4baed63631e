#include "panels/LogPanel.h"

#include <QApplication>
#include <QClipboard>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTime>
#include <QVBoxLayout>

namespace harley::ui {

LogPanel::LogPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  view_ = new QPlainTextEdit;
  view_->setObjectName("log");
  view_->setReadOnly(true);
  view_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  view_->setToolTip(tr("Every message and error of this session, with the time it was given"));
  layout->addWidget(view_);
  auto* buttons = new QHBoxLayout;
  copy_ = new QPushButton(tr("Copy all"));
  copy_->setObjectName("copyLog");
  copy_->setToolTip(tr("Copy the whole log to the clipboard"));
  buttons->addStretch();
  buttons->addWidget(copy_);
  layout->addLayout(buttons);
  connect(copy_, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(text()); });
}

void LogPanel::add(Level level, const QString& text) {
  const QString stamp = QTime::currentTime().toString("hh:mm:ss");
  const QString mark = level == Level::Error ? tr("error: ") : QString();
  view_->appendPlainText(stamp + "  " + mark + text);
  ++entries_;
}

QString LogPanel::text() const { return view_->toPlainText(); }

}  // namespace harley::ui
