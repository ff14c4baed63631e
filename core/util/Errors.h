#pragma once
/// \file Errors.h
/// Typed exceptions for problems a user can act on. Internal invariant breaks are assertions, not these.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace harley {

/// A malformed or unreadable input file. what() is "FILE:LINE: message" (or "FILE: message" when the
/// problem has no line, such as a file that cannot be opened).
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::size_t line, const std::string& message)
      : std::runtime_error(line > 0 ? file + ":" + std::to_string(line) + ": " + message
                                    : file + ": " + message),
        file_(std::move(file)),
        line_(line) {}
  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }

 private:
  std::string file_;
  std::size_t line_;
};

/// A request the geometry cannot satisfy (all points collinear, fewer than three distinct points, ...).
class GeometryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A request the engine cannot carry out as asked, whatever the input's content: a target no triangle can
/// meet (a minimum angle of 60 degrees), refinement with neither a target nor a cell limit, more parts than
/// cells, a smoothing coefficient outside [0, 1]. what() is the reason in the user's terms. The CLI exits 1
/// with it (not 2, which is for a malformed command line); the studio shows it as the operation's failure.
/// A std::invalid_argument, so a caller that treats every bad argument alike still catches it.
class ImpossibleRequest : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// An output file that could not be written. Nothing was left behind at the target path.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown out of a long operation when its observer asked to cancel. The mesh the operation worked on is
/// left valid (every insertion is completed or not started).
class OperationCancelled : public std::runtime_error {
 public:
  OperationCancelled() : std::runtime_error("operation cancelled") {}
};

}  // namespace harley
