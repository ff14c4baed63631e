#include "panels/DocumentWindow.h"

#include <QTextBrowser>
#include <QVBoxLayout>

namespace harley::ui {

DocumentWindow::DocumentWindow(const QString& title, QWidget* parent) : QWidget(parent, Qt::Window) {
  setWindowTitle(title);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  browser_ = new QTextBrowser;
  browser_->setObjectName("documentText");
  browser_->setReadOnly(true);
  browser_->setOpenExternalLinks(true);
  layout->addWidget(browser_);
  resize(820, 900);
}

void DocumentWindow::setMarkdown(const QString& markdown, const QString& folder) {
  browser_->setSearchPaths(folder.isEmpty() ? QStringList() : QStringList{folder});
  browser_->setMarkdown(markdown);
}

}  // namespace harley::ui
