#pragma once
/// \file Lexer.h
/// The common lexical rules of HARLEY's ASCII files (formats.md): numbers separated by spaces, tabs, commas
/// or newlines; `!` starts a comment to the end of the line; reals in any form strtod accepts, including a
/// Fortran `D` exponent. Tracks line numbers for messages.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "geometry/CoordinateRange.h"
#include "io/ParallelFileRead.h"

namespace harley {

class Lexer {
 public:
  /// `text` must outlive the lexer; `name` is the file name used in messages.
  Lexer(std::string_view text, std::string name);
  /// A lexer over a part of a larger text that starts on line `firstLine` of it (for messages).
  Lexer(std::string_view text, std::string name, std::size_t firstLine);

  /// The text not yet consumed, and the line it starts on (to hand the rest to a reader of parts).
  std::string_view rest() const { return text_.substr(pos_); }
  std::size_t restLine() const { return line_; }

  /// True when only separators and comments remain.
  bool atEnd();
  /// Line of the next token; at the end of the text, the line of the last token (where the data stop).
  std::size_t line();
  /// Bytes not yet consumed: an upper bound for how many numbers can still follow (used to refuse counts
  /// the file cannot hold before allocating anything).
  std::size_t remainingBytes() const { return text_.size() - pos_; }
  /// An upper bound for how many records of `numbersPerRecord` numbers the rest of the text can hold: every
  /// number needs at least one character and one separator before it.
  std::size_t maxRecords(std::size_t numbersPerRecord) const {
    return (remainingBytes() + 1) / (2 * numbersPerRecord);
  }

  /// Reads a non-negative integer count; throws InputError naming `what` if the next token is missing or is
  /// not a non-negative integer no larger than `maxValue`.
  std::size_t readCount(std::string_view what, std::size_t maxValue);
  /// Reads a finite real; throws InputError naming `what` otherwise.
  double readReal(std::string_view what);
  /// Reads an integer (may be negative); throws InputError naming `what` otherwise.
  long long readInt(std::string_view what);

  /// The same, with the description built by `describe()` only when the read fails (reading millions of
  /// numbers must not format millions of messages).
  template <class Describe>
  requires std::is_invocable_r_v<std::string, Describe&> std::size_t readCount(Describe&& describe,
                                                                               std::size_t maxValue) {
    std::size_t value = 0;
    const Problem problem = scanCount(value, maxValue);
    if (problem != Problem::kNone) failNumber(describe(), problem, maxValue);
    return value;
  }
  template <class Describe>
  requires std::is_invocable_r_v<std::string, Describe&>
  double readReal(Describe&& describe) {
    double value = 0.0;
    const Problem problem = scanReal(value);
    if (problem != Problem::kNone) failNumber(describe(), problem, 0);
    return value;
  }
  /// A real that is a coordinate the engine decides exactly (geometry/CoordinateRange.h); throws
  /// InputError naming what `describe()` says otherwise.
  template <class Describe>
  requires std::is_invocable_r_v<std::string, Describe&>
  double readCoordinate(Describe&& describe) {
    double value = 0.0;
    Problem problem = scanReal(value);
    if (problem == Problem::kNone && !isDecidableCoordinate(value)) problem = Problem::kCoordinateRange;
    if (problem != Problem::kNone) failNumber(describe(), problem, 0);
    return value;
  }
  template <class Describe>
  requires std::is_invocable_r_v<std::string, Describe&>
  long long readInt(Describe&& describe) {
    long long value = 0;
    const Problem problem = scanInt(value);
    if (problem != Problem::kNone) failNumber(describe(), problem, 0);
    return value;
  }

  /// Whether `c` ends a token: a separator (space, tab, comma, CR, LF) or a comment's `!`.
  static bool endsToken(char c);
  /// One whole token (as this lexer cuts them) read as readCoordinate reads it: the value, or nothing for
  /// any token readCoordinate would refuse, for readers of their own that leave the explaining to a Lexer.
  static std::optional<double> coordinateOf(std::string_view token);

  /// The next token as it stands, uninterpreted (empty at the end of the text).
  std::string_view readToken() { return takeToken(); }

  /// Line of the token read last (1 before any).
  std::size_t tokenLine() const { return tokenLine_; }
  /// How many tokens have been read so far.
  std::size_t tokenCount() const { return tokenCount_; }
  /// Line of the token with 0-based position `index` in the text (for messages about a record found wrong
  /// after it was read); the end line if the text has fewer tokens. Rescans the text: for error paths only.
  std::size_t lineOfToken(std::size_t index) const;

  /// Throws InputError at the current line with `message`.
  [[noreturn]] void fail(const std::string& message);
  [[noreturn]] void failAt(std::size_t line, const std::string& message);
  const std::string& name() const { return name_; }

  /// `"token"` as it should appear in a message: quoted, control bytes escaped, long tokens shortened.
  static std::string quote(std::string_view token);

 private:
  enum class Problem {
    kNone,
    kEnd,
    kMalformed,
    kNotFinite,
    kOutOfRange,
    kNegative,
    kTooLarge,
    kNotInteger,
    kCoordinateRange
  };

  /// The next token, empty at the end of the text.
  std::string_view takeToken();
  void skipSeparators();
  std::size_t endLine() const;
  Problem scanCount(std::size_t& value, std::size_t maxValue);
  Problem scanReal(double& value);
  /// A whole token read as a finite real (scanReal's reading, without the lexer).
  static Problem parseReal(std::string_view token, double& value);
  Problem scanInt(long long& value);
  [[noreturn]] void failNumber(std::string_view what, Problem problem, std::size_t maxValue);

  std::string_view text_;
  std::string name_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::string_view token_;
  std::size_t tokenLine_ = 1;
  std::size_t lastTokenLine_ = 1;
  std::size_t tokenCount_ = 0;
};

/// The whole content of a file; throws InputError("FILE: cannot read: reason") if it cannot be read.
std::string readTextFile(const std::string& path);

/// The content of an input file for parsing, read into memory. (Mapping the file would spare the copy, but
/// a file truncated by another process while mapped kills the reader with SIGBUS; a copy cannot.) A large
/// regular file is read on every thread (io/ParallelFileRead.h), any other in order by readTextFile.
class InputText {
 public:
  explicit InputText(const std::string& path);
  std::string_view text() const { return bytes_.data ? bytes_.text() : std::string_view(copy_); }

 private:
  FileBytes bytes_;
  std::string copy_;
};

}  // namespace harley
