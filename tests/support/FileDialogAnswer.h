#pragma once
// Answers the next modal file dialog the way a person does: the name typed in its file name box, then its
// Save (or Open) button clicked. For the studio tests whose buttons ask where to write.
#include <QApplication>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QLineEdit>
#include <QPushButton>
#include <QTimer>
#include <QtTest>
#include <memory>

namespace harley::test {

/// Schedules the answer: polls for the modal QFileDialog, then types `path` and accepts it.
inline void answerNextFileDialog(const QString& path) {
  auto attempt = std::make_shared<std::function<void()>>();
  *attempt = [path, weak = std::weak_ptr<std::function<void()>>(attempt)] {
    if (auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
      auto* edit = dialog->findChild<QLineEdit*>("fileNameEdit");
      auto* buttons = dialog->findChild<QDialogButtonBox*>("buttonBox");
      QPushButton* accept = buttons ? buttons->button(QDialogButtonBox::Save) : nullptr;
      if (!accept && buttons) accept = buttons->button(QDialogButtonBox::Open);
      if (edit && accept) {
        edit->setText(path);
        QTest::mouseClick(accept, Qt::LeftButton);
        return;
      }
    }
    if (auto again = weak.lock()) QTimer::singleShot(20, [again] { (*again)(); });
  };
  QTimer::singleShot(0, [attempt] { (*attempt)(); });
}

}  // namespace harley::test
