#pragma once
/// \file FarFieldText.h
/// The one parser of a far field's text, `circle:R:N` or `rect:XMIN,YMIN,XMAX,YMAX:N` (lengths in chords,
/// N points; pipeline/AirfoilInput.h), for `harley --far-field` and the studio's `far-field` command.

#include <string>

#include "pipeline/AirfoilInput.h"

namespace harley::pipeline {

/// Parses `text`. Throws std::invalid_argument whose message starts with `what` (the flag or command that
/// took the text): "WHAT takes circle:R:N or rect:XMIN,YMIN,XMAX,YMAX:N, not \"...\"", or which bound a
/// value breaks (R > 0 and N >= 3; XMAX > XMIN, YMAX > YMIN and N >= 2).
FarField parseFarField(const std::string& text, const std::string& what);

/// The text parseFarField reads back as `farField` (shortest exact reals).
std::string farFieldText(const FarField& farField);

}  // namespace harley::pipeline
