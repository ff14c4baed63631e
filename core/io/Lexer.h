#pragma once
/// \file Lexer.h
/// The common lexical rules of HARLEY's ASCII files (formats.md): numbers separated by spaces, tabs, commas
/// or newlines; `!` starts a comment to the end of the line; reals in any form strtod accepts, including a
/// Fortran `D` exponent. Tracks line numbers for messages.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace harley {

class Lexer {
 public:
  /// `text` must outlive the lexer; `name` is the file name used in messages.
  Lexer(std::string_view text, std::string name);

  /// True when only separators and comments remain.
  bool atEnd();
  /// Line of the next token (or of the end of the text).
  std::size_t line();
  /// Bytes not yet consumed: an upper bound for how many numbers can still follow (used to refuse counts
  /// the file cannot hold before allocating anything).
  std::size_t remainingBytes() const { return text_.size() - pos_; }

  /// Reads a non-negative integer count; throws InputError naming `what` if the next token is missing or is
  /// not a non-negative integer no larger than `maxValue`.
  std::size_t readCount(std::string_view what, std::size_t maxValue);
  /// Reads a finite real; throws InputError naming `what` otherwise.
  double readReal(std::string_view what);
  /// Reads an integer (may be negative); throws InputError naming `what` otherwise.
  long long readInt(std::string_view what);

  /// Throws InputError at the current line with `message`.
  [[noreturn]] void fail(const std::string& message);
  [[noreturn]] void failAt(std::size_t line, const std::string& message);
  const std::string& name() const { return name_; }

 private:
  std::string_view nextToken(std::string_view what);
  void skipSeparators();
  std::string_view text_;
  std::string name_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

}  // namespace harley
