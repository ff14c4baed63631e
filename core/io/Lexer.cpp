#include "io/Lexer.h"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <system_error>

#include "util/Errors.h"
#include "util/Parallel.h"

namespace harley {

namespace {

constexpr std::size_t kQuotedTokenLimit = 40;

bool isSeparator(char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r' || c == '\n'; }

bool isHexDigit(char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }

enum class RealForm { kValid, kMalformed, kOverflow };

// Hexadecimal floats ("0x1.8p3"): strtod accepts them, std::from_chars only without the "0x" prefix.
RealForm parseHexReal(std::string_view digits, double& value) {
  if (digits.empty() || !(isHexDigit(digits[0]) || digits[0] == '.')) return RealForm::kMalformed;
  const char* last = digits.data() + digits.size();
  const auto [end, ec] = std::from_chars(digits.data(), last, value, std::chars_format::hex);
  if (end != last || ec == std::errc::invalid_argument) return RealForm::kMalformed;
  if (ec != std::errc::result_out_of_range) return RealForm::kValid;
  value = std::strtod(("0x" + std::string(digits)).c_str(), nullptr);
  return std::isinf(value) ? RealForm::kOverflow : RealForm::kValid;
}

// An unsigned decimal real. A Fortran D exponent ("1.0D-02"), which std::from_chars does not take, is read
// from a copy with the D made an E.
RealForm parseDecimalReal(std::string_view digits, double& value) {
  const char* last = digits.data() + digits.size();
  std::from_chars_result read = std::from_chars(digits.data(), last, value);
  std::array<char, 64> shortCopy;
  std::string longCopy;
  // A Fortran D exponent stops std::from_chars at the D: only then is the token copied with an E for it
  // (millions of plain numbers are read without a second look at their characters).
  if (read.ptr != last && std::any_of(read.ptr, last, [](char c) { return c == 'd' || c == 'D'; })) {
    char* copy = shortCopy.data();
    if (digits.size() > shortCopy.size()) {
      longCopy.assign(digits);
      copy = longCopy.data();
    }
    for (std::size_t i = 0; i < digits.size(); ++i)
      copy[i] = digits[i] == 'd' || digits[i] == 'D' ? 'e' : digits[i];
    digits = std::string_view(copy, digits.size());
    last = digits.data() + digits.size();
    read = std::from_chars(digits.data(), last, value);
  }
  if (read.ptr != last || read.ec == std::errc::invalid_argument) return RealForm::kMalformed;
  // Out of range is an overflow or an underflow; strtod tells which (it takes an underflow as 0 or a
  // subnormal).
  if (read.ec != std::errc::result_out_of_range) return RealForm::kValid;
  value = std::strtod(std::string(digits).c_str(), nullptr);
  return std::isinf(value) ? RealForm::kOverflow : RealForm::kValid;
}

}  // namespace

Lexer::Lexer(std::string_view text, std::string name) : text_(text), name_(std::move(name)) {}

Lexer::Lexer(std::string_view text, std::string name, std::size_t firstLine)
    : text_(text),
      name_(std::move(name)),
      line_(firstLine),
      tokenLine_(firstLine),
      lastTokenLine_(firstLine) {}

void Lexer::skipSeparators() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (c == ' ' || c == '\t' || c == ',' || c == '\r') {
      ++pos_;
    } else if (c == '!') {
      const std::size_t newline = text_.find('\n', pos_);
      pos_ = newline == std::string_view::npos ? text_.size() : newline;
    } else {
      break;
    }
  }
}

bool Lexer::atEnd() {
  skipSeparators();
  return pos_ == text_.size();
}

// "Found end of file" is reported where the data stop, which is where a missing number was meant to be.
std::size_t Lexer::endLine() const { return lastTokenLine_; }

std::size_t Lexer::line() { return atEnd() ? endLine() : line_; }

std::string_view Lexer::takeToken() {
  skipSeparators();
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !endsToken(text_[pos_])) ++pos_;
  token_ = text_.substr(start, pos_ - start);
  if (!token_.empty()) {
    lastTokenLine_ = line_;
    ++tokenCount_;
  }
  tokenLine_ = lastTokenLine_;
  return token_;
}

std::size_t Lexer::lineOfToken(std::size_t index) const {
  Lexer scan(text_, std::string());
  for (std::size_t i = 0; i < index; ++i) {
    if (scan.takeToken().empty()) break;
  }
  return scan.line();
}

bool Lexer::endsToken(char c) { return isSeparator(c) || c == '!'; }

std::optional<double> Lexer::coordinateOf(std::string_view token) {
  double value = 0.0;
  if (token.empty() || parseReal(token, value) != Problem::kNone || !isDecidableCoordinate(value))
    return std::nullopt;
  return value;
}

Lexer::Problem Lexer::scanReal(double& value) {
  const std::string_view token = takeToken();
  if (token.empty()) return Problem::kEnd;
  return parseReal(token, value);
}

Lexer::Problem Lexer::parseReal(std::string_view token, double& value) {
  std::string_view body = token;
  const bool negative = body[0] == '-';
  if (body[0] == '+' || body[0] == '-') {
    body.remove_prefix(1);
    if (body.empty() || body[0] == '+' || body[0] == '-') return Problem::kMalformed;
  }
  const bool hex = body.size() > 1 && body[0] == '0' && (body[1] == 'x' || body[1] == 'X');
  const RealForm form = hex ? parseHexReal(body.substr(2), value) : parseDecimalReal(body, value);
  if (form == RealForm::kMalformed) return Problem::kMalformed;
  if (negative) value = -value;
  if (std::isnan(value)) return Problem::kNotFinite;
  if (std::isinf(value)) return form == RealForm::kOverflow ? Problem::kOutOfRange : Problem::kNotFinite;
  return Problem::kNone;
}

Lexer::Problem Lexer::scanInt(long long& value) {
  const std::string_view token = takeToken();
  if (token.empty()) return Problem::kEnd;
  std::string_view digits = token;
  if (digits[0] == '+') digits.remove_prefix(1);
  if (digits.empty() || (digits[0] == '-' && token[0] == '+')) return Problem::kMalformed;
  const char* last = digits.data() + digits.size();
  const auto [end, ec] = std::from_chars(digits.data(), last, value);
  if (ec == std::errc() && end == last) return Problem::kNone;
  if (ec == std::errc::result_out_of_range && end == last) return Problem::kOutOfRange;
  // Say "not an integer" for "3.0" or "1e3", which a reader of the file may well have meant.
  double real = 0.0;
  const auto [realEnd, realEc] = std::from_chars(digits.data(), last, real);
  return realEc != std::errc::invalid_argument && realEnd == last ? Problem::kNotInteger
                                                                  : Problem::kMalformed;
}

Lexer::Problem Lexer::scanCount(std::size_t& value, std::size_t maxValue) {
  long long number = 0;
  const Problem problem = scanInt(number);
  if (problem == Problem::kOutOfRange) return token_[0] == '-' ? Problem::kNegative : Problem::kTooLarge;
  if (problem != Problem::kNone) return problem;
  if (number < 0) return Problem::kNegative;
  if (static_cast<unsigned long long>(number) > maxValue) return Problem::kTooLarge;
  value = static_cast<std::size_t>(number);
  return Problem::kNone;
}

std::size_t Lexer::readCount(std::string_view what, std::size_t maxValue) {
  std::size_t value = 0;
  const Problem problem = scanCount(value, maxValue);
  if (problem != Problem::kNone) failNumber(what, problem, maxValue);
  return value;
}

double Lexer::readReal(std::string_view what) {
  double value = 0.0;
  const Problem problem = scanReal(value);
  if (problem != Problem::kNone) failNumber(what, problem, 0);
  return value;
}

long long Lexer::readInt(std::string_view what) {
  long long value = 0;
  const Problem problem = scanInt(value);
  if (problem != Problem::kNone) failNumber(what, problem, 0);
  return value;
}

std::string Lexer::quote(std::string_view token) {
  std::string quoted = "\"";
  const std::size_t shown = std::min(token.size(), kQuotedTokenLimit);
  for (std::size_t i = 0; i < shown; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c < 0x20 || c >= 0x7f || c == '"' || c == '\\') {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
      quoted += escaped;
    } else {
      quoted += static_cast<char>(c);
    }
  }
  if (shown < token.size()) quoted += "...";
  return quoted + "\"";
}

void Lexer::failNumber(std::string_view what, Problem problem, std::size_t maxValue) {
  std::string message = "expected " + std::string(what) + ", found ";
  if (problem == Problem::kEnd) failAt(tokenLine_, message + "end of file");
  message += quote(token_);
  switch (problem) {
    case Problem::kNotFinite:
      message += " (NaN and infinite values are not allowed)";
      break;
    case Problem::kOutOfRange:
      message += " (out of range)";
      break;
    case Problem::kNegative:
      message += " (a count cannot be negative)";
      break;
    case Problem::kTooLarge:
      message += " (more than the maximum " + std::to_string(maxValue) + ")";
      break;
    case Problem::kNotInteger:
      message += " (not an integer)";
      break;
    case Problem::kCoordinateRange:
      message +=
          " (a coordinate must be 0 or between 1e-40 and 1e40 in magnitude, where the exact predicates "
          "decide without overflow or underflow: scale the input)";
      break;
    default:
      break;
  }
  failAt(tokenLine_, message);
}

void Lexer::fail(const std::string& message) { failAt(line(), message); }

void Lexer::failAt(std::size_t line, const std::string& message) { throw InputError(name_, line, message); }

std::string readTextFile(const std::string& path) {
  const auto reason = [&] { return std::string("cannot read: ") + std::strerror(errno); };
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw InputError(path, 0, reason());
  struct stat status {};
  if (::fstat(::fileno(file.get()), &status) != 0) throw InputError(path, 0, reason());
  if (S_ISDIR(status.st_mode)) throw InputError(path, 0, "cannot read: it is a directory");
  std::string text;
  if (S_ISREG(status.st_mode) && status.st_size > 0) {
    text.resize(static_cast<std::size_t>(status.st_size));
    text.resize(std::fread(text.data(), 1, text.size(), file.get()));
  }
  // Whatever the size said, read on to the end: pipes and /proc files report none.
  std::array<char, 1 << 16> chunk;
  while (!std::ferror(file.get()) && !std::feof(file.get())) {
    const std::size_t got = std::fread(chunk.data(), 1, chunk.size(), file.get());
    text.append(chunk.data(), got);
    if (got < chunk.size()) break;
  }
  if (std::ferror(file.get())) throw InputError(path, 0, reason());
  return text;
}

InputText::InputText(const std::string& path) {
  // Below this size one thread reads as fast (a 10^6-point file is about 40 MB).
  constexpr std::size_t kParallelReadBytes = std::size_t{8} << 20;
  // A thread for every 4 MB at most: on a machine of many cores a file just over the threshold is not cut
  // into slivers of a few kilobytes, each a thread's start.
  constexpr std::size_t kBytesPerThread = std::size_t{4} << 20;
  std::error_code unknown;
  const std::uintmax_t size = std::filesystem::file_size(path, unknown);
  const std::size_t parts =
      unknown ? 1 : std::min<std::size_t>(threadCount(), std::max<std::uintmax_t>(1, size / kBytesPerThread));
  if (!readFileInParallel(path, parts, kParallelReadBytes, bytes_)) copy_ = readTextFile(path);
}

}  // namespace harley
