#include "io/TextLines.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "geometry/CoordinateRange.h"
#include "io/Lexer.h"
#include "util/Errors.h"

namespace harley {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

}  // namespace

TextLines::TextLines(std::string_view text, std::string name, char comment)
    : text_(text), name_(std::move(name)), comment_(comment) {}

bool TextLines::next() {
  while (pos_ < text_.size()) {
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    std::string_view lineText = text_.substr(pos_, end - pos_);
    pos_ = end < text_.size() ? end + 1 : text_.size();  // a last line without '\n' ends the text
    line_ = nextLine_++;
    if (comment_ != '\0') lineText = lineText.substr(0, std::min(lineText.find(comment_), lineText.size()));
    while (!lineText.empty() && isSpace(lineText.front())) lineText.remove_prefix(1);
    while (!lineText.empty() && isSpace(lineText.back())) lineText.remove_suffix(1);
    words_.clear();
    std::size_t k = 0;
    while (k < lineText.size()) {
      while (k < lineText.size() && isSpace(lineText[k])) ++k;
      const std::size_t start = k;
      while (k < lineText.size() && !isSpace(lineText[k])) ++k;
      if (k > start) words_.push_back(lineText.substr(start, k - start));
    }
    lineText_ = lineText;
    if (!words_.empty()) return true;
  }
  words_.clear();
  lineText_ = {};
  return false;
}

void TextLines::expectNext(std::string_view what) {
  if (!next()) failAt(nextLine_ > 1 ? nextLine_ - 1 : 1, "the file ends before " + std::string(what));
}

void TextLines::expectWords(std::size_t n, std::string_view what) const {
  if (words_.size() < n)
    fail("expected " + std::string(what) + " (" + std::to_string(n) + " words), found " +
         std::to_string(words_.size()));
}

std::uint64_t TextLines::count(std::size_t i, std::string_view what, std::uint64_t maxValue) const {
  const std::string_view w = word(i);
  if (w.empty()) fail("missing " + std::string(what));
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), value);
  if (ec != std::errc() || end != w.data() + w.size())
    fail(std::string(what) + " must be a whole number >= 0, not " + Lexer::quote(w));
  if (value > maxValue)
    fail(std::string(what) + " " + std::string(w) + " is larger than " + std::to_string(maxValue));
  return value;
}

long long TextLines::integer(std::size_t i, std::string_view what) const {
  const std::string_view w = word(i);
  if (w.empty()) fail("missing " + std::string(what));
  long long value = 0;
  const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), value);
  if (ec != std::errc() || end != w.data() + w.size())
    fail(std::string(what) + " must be a whole number, not " + Lexer::quote(w));
  return value;
}

double TextLines::real(std::size_t i, std::string_view what) const {
  const std::string_view w = word(i);
  if (w.empty()) fail("missing " + std::string(what));
  const std::string s(w);
  char* end = nullptr;
  const double value = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') fail(std::string(what) + " is not a number: " + Lexer::quote(w));
  if (!std::isfinite(value)) fail(std::string(what) + " is not a finite number: " + Lexer::quote(w));
  return value;
}

double TextLines::coordinate(std::size_t i, std::string_view what) const {
  const double value = real(i, what);
  if (!isDecidableCoordinate(value))
    fail(std::string(what) + " " + std::string(word(i)) +
         " is outside the coordinates the engine decides exactly (0, or 1e-40 to 1e40 in magnitude)");
  return value;
}

void TextLines::fail(const std::string& message) const { failAt(line_ > 0 ? line_ : 1, message); }

void TextLines::failAt(std::size_t line, const std::string& message) const {
  throw InputError(name_, line, message);
}

}  // namespace harley
