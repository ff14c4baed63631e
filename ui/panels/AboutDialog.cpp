#include "panels/AboutDialog.h"

#include <vtkVersion.h>

#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "model/AppResources.h"

namespace harley::ui {

AboutDialog::AboutDialog(QWidget* parent) : QDialog(parent) {
  setObjectName("aboutDialog");
  setWindowTitle(tr("About HARLEY Studio"));
  const QIcon icon = applicationIcon();
  setWindowIcon(icon);

  auto* picture = new QLabel;
  picture->setPixmap(icon.pixmap(96, 96));
  picture->setToolTip(tr("The HARLEY Studio icon: an airfoil in a triangulated field"));

  versionLabel_ = new QLabel(tr("<b>HARLEY Studio %1</b>").arg(versionString()));
  versionLabel_->setObjectName("versionLabel");
  versionLabel_->setToolTip(tr("The version of this build"));
  auto* about =
      new QLabel(tr("A 2-D triangulator and mesh generator for computational fluid dynamics: "
                    "incremental point insertion with local edge swapping (MaxMin and MinMax), "
                    "after NASA's HARLEY, with exact geometric predicates."));
  about->setWordWrap(true);
  auto* runtime =
      new QLabel(tr("Running with Qt %1 and VTK %2.")
                     .arg(QString::fromLatin1(qVersion()), QString::fromLatin1(vtkVersion::GetVTKVersion())));
  runtime->setToolTip(tr("The versions of the shared libraries this process loaded"));

  auto* heading = new QVBoxLayout;
  heading->addWidget(versionLabel_);
  heading->addWidget(about);
  heading->addWidget(runtime);
  auto* top = new QHBoxLayout;
  top->addWidget(picture, 0, Qt::AlignTop);
  top->addLayout(heading, 1);

  licences_ = new QTextBrowser;
  licences_->setObjectName("licences");
  licences_->setOpenExternalLinks(true);
  licences_->setMarkdown(thirdPartyLicences());
  licences_->setToolTip(tr("The libraries and data HARLEY Studio uses, and their licences"));

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  buttons->button(QDialogButtonBox::Close)->setToolTip(tr("Close this window"));
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(licences_, 1);
  layout->addWidget(buttons);
  resize(720, 560);
}

}  // namespace harley::ui
