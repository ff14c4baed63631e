#include "model/AppResources.h"

#include <QFile>

#include "Version.h"

// Q_INIT_RESOURCE names a function of the global namespace, so it is called from one here.
static void registerStudioResources() { Q_INIT_RESOURCE(studio_resources); }

namespace harley::ui {

void initResources() {
  static const bool registered = [] {
    registerStudioResources();
    return true;
  }();
  (void)registered;
}

QIcon applicationIcon() {
  initResources();
  QIcon icon;
  for (int size : {16, 22, 24, 32, 48, 64, 128, 256})
    icon.addFile(QStringLiteral(":/harley-studio/icons/harley-studio-%1.png").arg(size), QSize(size, size));
  return icon;
}

QString thirdPartyLicences() {
  initResources();
  QFile file(QStringLiteral(":/harley-studio/licences/THIRD-PARTY.md"));
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(file.readAll());
}

QString versionString() { return QStringLiteral(HARLEY_STUDIO_VERSION); }

}  // namespace harley::ui
