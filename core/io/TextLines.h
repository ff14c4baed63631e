#pragma once
/// \file TextLines.h
/// The line-by-line reading the solver formats share (SU2, Gmsh, Triangle, the marker sidecar): each line
/// split into words at white space, a comment character starting a comment to the end of the line, blank
/// lines skipped, and the numbers of a line read with messages that name the file and the line. (HARLEY's
/// own files use io/Lexer.h, whose rules are the manual's.)

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace harley {

class TextLines {
 public:
  /// `text` must outlive the reader; `name` is the file name in messages; `comment` starts a comment ('\0':
  /// none).
  TextLines(std::string_view text, std::string name, char comment = '\0');

  /// Moves to the next line that has a word; false at the end of the text.
  bool next();
  /// The same, throwing InputError ("... ends before `what`") at the end of the text.
  void expectNext(std::string_view what);
  /// The current line's number (1-based) and its words.
  std::size_t line() const { return line_; }
  const std::vector<std::string_view>& words() const { return words_; }
  std::size_t size() const { return words_.size(); }
  std::string_view word(std::size_t i) const { return i < words_.size() ? words_[i] : std::string_view(); }
  /// The current line as it stands, comment removed, white space trimmed at both ends.
  std::string_view text() const { return lineText_; }

  /// Word i as a whole number in [0, maxValue]; InputError naming `what` otherwise.
  std::uint64_t count(std::size_t i, std::string_view what, std::uint64_t maxValue) const;
  /// Word i as an integer (may be negative).
  long long integer(std::size_t i, std::string_view what) const;
  /// Word i as a finite real.
  double real(std::size_t i, std::string_view what) const;
  /// Word i as a coordinate the engine decides exactly (geometry/CoordinateRange.h).
  double coordinate(std::size_t i, std::string_view what) const;
  /// Fails unless the line has at least `n` words (`what`: what they are).
  void expectWords(std::size_t n, std::string_view what) const;

  /// An upper bound for the lines still to come (to refuse a count the file cannot hold before allocating).
  std::size_t maxLinesLeft() const { return (text_.size() - pos_) / 2 + 1; }

  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void failAt(std::size_t line, const std::string& message) const;
  const std::string& name() const { return name_; }

 private:
  std::string_view text_;
  std::string name_;
  char comment_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
  std::size_t nextLine_ = 1;
  std::string_view lineText_;
  std::vector<std::string_view> words_;
};

}  // namespace harley
