#pragma once
/// \file SolutionFile.h
/// Reading and writing the solution file (`-is` input, `-os` output), shared/guides/formats.md section 3:
/// three Fortran unformatted sequential records (n_points; fsmach alpha re time; the four variables, each
/// over all vertices), little- or big-endian, REAL*4 or REAL*8, told from the record markers; or the same
/// records as ASCII text.

#include <cstddef>
#include <string>
#include <string_view>

#include "io/Solution.h"
#include "util/Progress.h"

namespace harley {

/// Reads a solution file of any of the five encodings (binary LE/BE x REAL*4/REAL*8, or ASCII); the
/// encoding found is kept in Solution::encoding. Throws InputError naming the file and the record (binary:
/// "FILE: record 3: ..."; ASCII: "FILE:LINE: ...") for a file that cannot be opened, a truncated record,
/// markers that disagree, a record of the wrong length, trailing data, or a value that is NaN or infinite.
/// `observer` (may be null) hears the values read ("Reading the solution", 4 x n_points) and may cancel
/// (OperationCancelled).
Solution readSolutionFile(const std::string& path, ProgressObserver* observer = nullptr);
/// The same from bytes in memory (`name` stands for the file in messages).
Solution parseSolution(std::string_view bytes, const std::string& name, ProgressObserver* observer = nullptr);

/// Writes the solution in `encoding`, atomically (the target keeps its old content if anything fails).
/// Reals are written exactly: binary as they are (REAL*4 rounds each value to float), ASCII with 17
/// significant digits. Throws OutputError.
void writeSolutionFile(const std::string& path, const Solution& solution, const SolutionEncoding& encoding);
/// The bytes writeSolutionFile would write.
std::string formatSolution(const Solution& solution, const SolutionEncoding& encoding);

}  // namespace harley
