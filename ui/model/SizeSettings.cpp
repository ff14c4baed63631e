#include "model/SizeSettings.h"

#include <QJsonArray>
#include <QString>
#include <stdexcept>

#include "size/SizeSpecText.h"

namespace harley::ui {

bool SizeSettings::operator==(const SizeSettings& other) const {
  return off == other.off && sizeFieldText(spec) == sizeFieldText(other.spec);
}

QJsonObject toJson(const SizeSettings& s) {
  QJsonArray off;
  for (const std::string& line : s.off) off.append(QString::fromStdString(line));
  return {{"file", QString::fromStdString(sizeFieldText(s.spec))}, {"off", off}};
}

SizeSettings sizeSettingsFrom(const QJsonObject& o) {
  SizeSettings s;
  for (const QJsonValue& line : o.value("off").toArray()) s.off.push_back(line.toString().toStdString());
  const QString text = o.value("file").toString();
  if (text.isEmpty()) return s;
  try {
    s.spec = parseSizeFieldText(text.toStdString(), "settings");
  } catch (const std::exception&) {
    // A settings file edited by hand into a bad size field: the defaults, as for any other bad value.
  }
  return s;
}

}  // namespace harley::ui
