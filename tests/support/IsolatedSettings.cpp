#include "support/IsolatedSettings.h"

#include <QDir>
#include <QFile>
#include <QtGlobal>
#include <cstdio>
#include <cstdlib>

namespace harley::test {

IsolatedSettings::IsolatedSettings() : dir_(QDir::tempPath() + "/harley-test-settings-XXXXXX") {
  if (!dir_.isValid()) {
    // Writing to the user's settings instead would be the very thing this prevents.
    std::fprintf(stderr, "IsolatedSettings: cannot make a temporary folder: %s\n",
                 qPrintable(dir_.errorString()));
    std::abort();
  }
  for (const auto& [variable, folder] :
       {std::pair{"XDG_CONFIG_HOME", "config"}, std::pair{"XDG_DATA_HOME", "data"},
        std::pair{"XDG_CACHE_HOME", "cache"}}) {
    const QString path = root() + "/" + folder;
    QDir().mkpath(path);
    qputenv(variable, QFile::encodeName(path));
  }
}

}  // namespace harley::test
