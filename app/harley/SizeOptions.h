#pragma once
// The size field's options (issue 19): --size-max, --size-min, --attractor, --size-box, --size-disc,
// --size-expr, --grading; parsed here into CommandLine::size, checked and built over the domain by the Case
// 2/3 run.
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

#include "CommandLine.h"
#include "io/PointFile.h"
#include "mesh/Mesh.h"
#include "size/GradedSizeField.h"

namespace harley::cli {

/// Parses one size-field option at `arg` (its value through `value`, parsed by size/SizeSpecText.h, the
/// file's parser too); false when `arg` is none. Throws UsageError for a value of the wrong form (not a
/// number, missing fields); the values themselves (a size <= 0, a ratio below 1, a curve) are checked by the
/// run, which exits 1 naming the option.
bool parseSizeOption(const std::string& arg, const std::function<std::string(const char*)>& value,
                     CommandLine& cl);

/// `cl` with the parts of its --size-field file first (read here: InputError "FILE:LINE: what" for a bad
/// file), then those of its flags; `cl` itself when there is no file.
CommandLine withSizeFieldFile(const CommandLine& cl);

/// A usage problem with the size options (empty when there is none): given to a run that refines no domain.
std::string sizeMisuse(const CommandLine& cl);

/// The field of the command line's size options over `domain` (null when none was given), after printing
/// "Size field: min H, max H, grading R". Throws ImpossibleRequest naming the option for a bad value.
std::shared_ptr<const GradedSizeField> sizeFieldFor(const CommandLine& cl, const Domain& domain,
                                                    std::ostream& out);

/// "Edges within [0.7, 1.4] of their size: 97.5% of 12345": how well the refined mesh follows `field`.
void printSizeShare(const Mesh& mesh, const SizeField& field, std::ostream& out);

/// `input` with the curves --curve-spacing names resampled, printing "Curve K resampled: N -> M points" for
/// each. Throws ImpossibleRequest naming the option for a curve the input does not have or a bad spacing.
PointInput withCurveSpacing(const CommandLine& cl, const PointInput& input, std::ostream& out);

/// The options' lines of the usage text.
const char* sizeUsageText();

}  // namespace harley::cli
