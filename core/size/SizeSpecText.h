#pragma once
/// \file SizeSpecText.h
/// A size field's parts as text: the one parser of the values harley's flags take (--attractor
/// curve:K:HMIN:D1:HMAX:D2, --size-box X0,Y0,X1,Y1:H:W, ...), shared by the command line and the size-field
/// file (`harley --size-field FILE`, the file the studio writes), and the writer of that file.
///
/// The file (docs/formats.md, "Size field file"): a first line `harley-size-field 1`, then one part per line
/// as NAME VALUE, NAME a flag without its dashes (size-max, size-min, attractor, size-box, size-disc,
/// size-expr, curve-spacing, grading) and VALUE as the flag takes it (for size-expr, the rest of the line);
/// `#` starts a comment line; blank lines are skipped.

#include <iosfwd>
#include <stdexcept>
#include <string>

#include "size/SizeSpec.h"

namespace harley {

/// A value of the wrong form (not a number, fields missing): what() names the option ("--attractor takes
/// ...").
class SizeTextError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Whether `name` (without dashes: "attractor") is a size-field option.
bool isSizeOption(const std::string& name);

/// Adds the part `name` VALUE to `spec` (scalars replace what was there). Throws SizeTextError for a value
/// of the wrong form; the values' ranges are validateSizeSpec's to check.
void applySizeOption(const std::string& name, const std::string& value, SizeSpec& spec);

/// Adds one line of a size-field file, `NAME VALUE`, to `spec` (the file's reader and the Size panel's rows).
/// Throws SizeTextError for an unknown part, a missing value or a value of the wrong form.
void applySizeLine(const std::string& line, SizeSpec& spec);

/// Reads a size-field file. Throws InputError "FILE:LINE: what" for a missing or wrong header, an unknown
/// part or a value of the wrong form, and "FILE: cannot open" when it cannot be read.
SizeSpec readSizeFieldFile(const std::string& path);

/// The same from a stream, `name` standing for the file in messages.
SizeSpec readSizeField(std::istream& in, const std::string& name);
/// The same from text (the studio's settings keep a size field as the file's text).
SizeSpec parseSizeFieldText(const std::string& text, const std::string& name);

/// `spec` as a size-field file's text: what writeSizeFieldFile writes.
std::string sizeFieldText(const SizeSpec& spec);

/// Writes `spec` as a size-field file through AtomicFileWriter (each number in the shortest form that reads
/// back as the same double, so the file reads back to the same spec). Throws OutputError when it cannot be
/// written.
void writeSizeFieldFile(const std::string& path, const SizeSpec& spec);

/// Adds `more`'s parts to `spec`; its scalars (maximum, minimum, a grading given) replace spec's.
void mergeSizeSpec(SizeSpec& spec, const SizeSpec& more);

}  // namespace harley
