#pragma once
/// \file DocumentWindow.h
/// A read-only window showing a Markdown text (Help > User guide, Help > Command reference): a
/// QTextBrowser, whose relative links and images are found in the given folder.

#include <QWidget>

class QTextBrowser;

namespace harley::ui {

class DocumentWindow : public QWidget {
  Q_OBJECT
 public:
  DocumentWindow(const QString& title, QWidget* parent = nullptr);
  /// Shows `markdown`, its images and links relative to `folder` (none when empty).
  void setMarkdown(const QString& markdown, const QString& folder = {});
  QTextBrowser* browser() const { return browser_; }

 private:
  QTextBrowser* browser_;
};

}  // namespace harley::ui
