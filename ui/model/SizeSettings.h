#pragma once
/// \file SizeSettings.h
/// The size field's settings (issue 19): the parts the Size panel shows and the size commands write, as the
/// engine's plain SizeSpec. They travel as the size-field file's text (core/size/SizeSpecText.h), the one
/// format harley reads, inside the settings' and the autosave's JSON ({"file": "harley-size-field 1\n...",
/// "off": ["attractor ...", ...]}).

#include <QJsonObject>
#include <string>
#include <vector>

#include "size/SizeSpec.h"

namespace harley::ui {

struct SizeSettings {
  SizeSpec spec;  ///< the parts that are on: what refine-size and save-size-field use
  /// The parts the Size panel has switched off, each a size-field file's line (`attractor curve:2:...`):
  /// kept to be switched on again, in no field and no file.
  std::vector<std::string> off;
  /// Equal when their size-field files are (reals with 17 digits: the same doubles).
  bool operator==(const SizeSettings& other) const;
};

QJsonObject toJson(const SizeSettings& s);
/// A missing or unreadable "file" gives no parts (the defaults).
SizeSettings sizeSettingsFrom(const QJsonObject& o);

}  // namespace harley::ui
