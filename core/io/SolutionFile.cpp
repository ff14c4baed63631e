#include "io/SolutionFile.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "io/AtomicFile.h"
#include "io/Lexer.h"
#include "util/Errors.h"

namespace harley {

namespace {

static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big,
              "byte swapping assumes a little- or big-endian host");

/// The four variables of record 3, in file order, as messages name them.
constexpr const char* kVariableNames[4] = {"the density (rho)", "the x momentum (rho*u)",
                                           "the y momentum (rho*v)", "the total energy (E)"};
constexpr double Conserved::*kVariables[4] = {&Conserved::rho, &Conserved::rhoU, &Conserved::rhoV,
                                              &Conserved::E};
/// The four reals of record 2, in file order.
constexpr const char* kHeaderNames[4] = {"fsmach", "alpha", "re", "time"};
constexpr double Solution::*kHeader[4] = {&Solution::fsmach, &Solution::alpha, &Solution::re,
                                          &Solution::time};

/// Fortran record markers are signed 4-byte integers: no record may be longer than this.
constexpr std::uint64_t kMaxRecordBytes = 0x7FFFFFFFu;
constexpr std::string_view kReadingStage = "Reading the solution";
constexpr std::int64_t kMaxPoints = std::numeric_limits<std::int32_t>::max();
/// Doubles of at least this magnitude round to an infinite float (halfway between FLT_MAX and 2^128).
constexpr double kFloatOverflow = 0x1.ffffffp127;

std::string str(std::uint64_t value) { return std::to_string(value); }

/// The shortest text that reads back as `value`.
std::string realText(double value) {
  char digits[32];
  const auto result = std::to_chars(digits, digits + sizeof digits, value);
  return std::string(digits, result.ptr);
}

std::string nonFiniteText(double value) { return std::isnan(value) ? "NaN" : "infinite"; }

std::uint32_t byteSwap(std::uint32_t x) {
  return (x >> 24) | ((x >> 8) & 0x0000FF00u) | ((x << 8) & 0x00FF0000u) | (x << 24);
}
std::uint64_t byteSwap(std::uint64_t x) {
  return (std::uint64_t{byteSwap(static_cast<std::uint32_t>(x))} << 32) |
         byteSwap(static_cast<std::uint32_t>(x >> 32));
}

constexpr bool kNativeBigEndian = std::endian::native == std::endian::big;

/// The unsigned integer stored at `p` in the given byte order.
template <class T>
T load(const char* p, bool bigEndian) {
  T value;
  std::memcpy(&value, p, sizeof value);
  return bigEndian == kNativeBigEndian ? value : byteSwap(value);
}

/// Appends `value` to `out` in the given byte order.
template <class T>
void store(char* out, T value, bool bigEndian) {
  const T ordered = bigEndian == kNativeBigEndian ? value : byteSwap(value);
  std::memcpy(out, &ordered, sizeof ordered);
}

/// True for a byte that may start an ASCII solution file: anything but NUL, DEL and the control characters
/// other than tab, newline, vertical tab, form feed and carriage return. Every record marker below 2^24 has
/// a zero byte, so a binary file with a wrong first marker is never taken for text.
bool isTextByte(char c) {
  const auto byte = static_cast<unsigned char>(c);
  return byte >= 0x20 ? byte != 0x7F : (byte >= '\t' && byte <= '\r');
}

// ---------------------------------------------------------------------------------------------------------
// Binary: Fortran unformatted sequential records.

class BinaryReader {
 public:
  BinaryReader(std::string_view bytes, const std::string& name, bool bigEndian, ProgressObserver* observer)
      : bytes_(bytes), name_(name), bigEndian_(bigEndian), observer_(observer) {}
  Solution read();

 private:
  [[noreturn]] void fail(int record, const std::string& message) const {
    throw InputError(name_, 0, "record " + std::to_string(record) + ": " + message);
  }
  std::size_t left() const { return bytes_.size() - pos_; }
  std::uint32_t marker(std::size_t at) const { return load<std::uint32_t>(bytes_.data() + at, bigEndian_); }
  double real(std::size_t at) const {
    if (realBytes_ == 8) return std::bit_cast<double>(load<std::uint64_t>(bytes_.data() + at, bigEndian_));
    return std::bit_cast<float>(load<std::uint32_t>(bytes_.data() + at, bigEndian_));
  }
  /// Reads the leading marker of `record`.
  std::uint32_t leadingMarker(int record);
  /// Takes the `length` bytes of data of `record` (whose leading marker was read) and its trailing marker;
  /// returns where the data start.
  std::size_t body(int record, std::uint32_t length);

  std::string_view bytes_;
  const std::string& name_;
  bool bigEndian_;
  ProgressObserver* observer_;
  int realBytes_ = 8;
  std::size_t pos_ = 0;
};

std::uint32_t BinaryReader::leadingMarker(int record) {
  if (left() == 0) fail(record, "missing: the file ends after record " + std::to_string(record - 1));
  if (left() < 4) fail(record, "truncated: the leading marker needs 4 bytes, " + str(left()) + " are left");
  const std::uint32_t length = marker(pos_);
  pos_ += 4;
  return length;
}

std::size_t BinaryReader::body(int record, std::uint32_t length) {
  if (length > left()) {
    fail(record, "truncated: the marker says " + str(length) + " bytes, " + str(left()) + " are left");
  }
  const std::size_t start = pos_;
  pos_ += length;
  if (left() < 4) {
    fail(record, "truncated: the trailing marker needs 4 bytes after the " + str(length) +
                     " bytes of data, " + str(left()) + " are left");
  }
  const std::uint32_t trailing = marker(pos_);
  if (trailing != length) {
    fail(record, "the leading marker says " + str(length) + " bytes, the trailing marker " + str(trailing));
  }
  pos_ += 4;
  return start;
}

Solution BinaryReader::read() {
  Solution solution;

  const std::uint32_t length1 = leadingMarker(1);
  if (length1 != 4) {
    fail(1, "the record is " + str(length1) + " bytes long: it must hold n_points, one 4-byte integer");
  }
  const auto points = std::bit_cast<std::int32_t>(marker(body(1, length1)));
  if (points <= 0) fail(1, "n_points is " + std::to_string(points) + ": a solution needs at least one point");
  const auto n = static_cast<std::uint64_t>(points);

  const std::uint32_t length2 = leadingMarker(2);
  if (length2 != 16 && length2 != 32) {
    fail(2, "the record is " + str(length2) +
                " bytes long: it must hold fsmach, alpha, re and time, 16 bytes as REAL*4 or 32 as REAL*8");
  }
  realBytes_ = static_cast<int>(length2 / 4);
  const std::size_t header = body(2, length2);
  for (int k = 0; k < 4; ++k) {
    const double value = real(header + static_cast<std::size_t>(k * realBytes_));
    if (!std::isfinite(value)) fail(2, std::string(kHeaderNames[k]) + " is " + nonFiniteText(value));
    solution.*kHeader[k] = value;
  }

  const std::string precision = "REAL*" + std::to_string(realBytes_);
  const std::uint64_t needed = 4 * n * static_cast<std::uint64_t>(realBytes_);
  const std::uint32_t length3 = leadingMarker(3);
  if (length3 != needed) {
    // Without a marker that agrees, a count the file cannot hold is the likelier fault.
    if (needed > left()) {
      fail(1, "n_points = " + str(n) + " is more than the file can hold: record 3 would be 4 x " + str(n) +
                  " x " + std::to_string(realBytes_) + " = " + str(needed) + " bytes (" + precision + "), " +
                  str(left()) + " are left (and record 3's marker says " + str(length3) + ")");
    }
    fail(3, "the record is " + str(length3) + " bytes long, but n_points = " + str(n) + " and " + precision +
                " make 4 x " + str(n) + " x " + std::to_string(realBytes_) + " = " + str(needed));
  }
  const std::size_t data = body(3, length3);
  // The whole record is there: only now is its count allocated.
  solution.values.resize(n);
  ProgressTicker ticker(observer_, kReadingStage, 4 * n);
  for (std::size_t v = 0; v < 4; ++v) {
    for (std::size_t j = 0; j < n; ++j) {
      ticker.tick(v * n + j);
      const double value = real(data + (v * n + j) * static_cast<std::size_t>(realBytes_));
      if (!std::isfinite(value)) {
        fail(3, std::string(kVariableNames[v]) + " at point " + str(j + 1) + " is " + nonFiniteText(value));
      }
      solution.values[j].*kVariables[v] = value;
    }
  }
  ticker.finish();
  if (left() != 0) fail(3, "the last record, yet " + str(left()) + " more bytes follow it");

  solution.encoding = {SolutionEncoding::Kind::Binary, realBytes_, bigEndian_};
  return solution;
}

/// The message for a file that starts with neither the marker 4 nor text.
[[noreturn]] void failFirstMarker(std::string_view bytes, const std::string& name) {
  if (bytes.size() < 4) {
    throw InputError(name, 0,
                     "record 1: truncated: the leading marker needs 4 bytes, " + str(bytes.size()) +
                         " are left (and the file is not ASCII text)");
  }
  const auto little = load<std::uint32_t>(bytes.data(), false);
  const auto big = load<std::uint32_t>(bytes.data(), true);
  const bool bigEndian = big < little;
  throw InputError(name, 0,
                   "record 1: the leading marker says " + str(bigEndian ? big : little) + " bytes (read " +
                       (bigEndian ? "big" : "little") +
                       "-endian), not 4: record 1 must hold n_points, one 4-byte integer (and the file is "
                       "not ASCII text either)");
}

// ---------------------------------------------------------------------------------------------------------
// ASCII: the same numbers as text (formats.md's common lexical rules).

Solution readAscii(std::string_view text, const std::string& name, ProgressObserver* observer) {
  Lexer lexer(text, name);
  Solution solution;
  const long long points = lexer.readInt("the number of points (n_points, record 1)");
  const std::size_t countLine = lexer.tokenLine();
  if (points <= 0) {
    lexer.failAt(countLine,
                 "n_points is " + std::to_string(points) + ": a solution needs at least one point");
  }
  if (points > kMaxPoints) {
    lexer.failAt(countLine, "n_points is " + std::to_string(points) + ", more than a 4-byte integer holds (" +
                                std::to_string(kMaxPoints) + ")");
  }
  for (int k = 0; k < 4; ++k) {
    solution.*kHeader[k] = lexer.readReal([&] { return std::string(kHeaderNames[k]) + " (record 2)"; });
  }
  const auto n = static_cast<std::size_t>(points);
  const std::size_t room = lexer.maxRecords(1);
  if (4 * n > room) {
    lexer.failAt(countLine, "n_points = " + str(n) + " is more than the file can hold: it needs 4 x " +
                                str(n) + " = " + str(4 * n) +
                                " values after record 2, and the rest of the file holds at most " +
                                str(room));
  }
  solution.values.resize(n);
  ProgressTicker ticker(observer, kReadingStage, 4 * n);
  for (std::size_t v = 0; v < 4; ++v) {
    for (std::size_t j = 0; j < n; ++j) {
      ticker.tick(v * n + j);
      solution.values[j].*kVariables[v] =
          lexer.readReal([&] { return std::string(kVariableNames[v]) + " at point " + str(j + 1); });
    }
  }
  ticker.finish();
  if (!lexer.atEnd()) {
    const std::string_view token = lexer.readToken();
    lexer.failAt(lexer.tokenLine(), "unexpected data after the last value (the total energy (E) at point " +
                                        str(n) + "): " + Lexer::quote(token));
  }
  solution.encoding = {SolutionEncoding::Kind::Ascii, 8, false};
  return solution;
}

// ---------------------------------------------------------------------------------------------------------
// Writing.

bool isBinary(const SolutionEncoding& encoding) { return encoding.kind == SolutionEncoding::Kind::Binary; }

/// Refuses, before anything is written, a solution the reader would refuse or that `encoding` cannot hold.
/// `target` names the output in messages.
void checkWritable(const Solution& solution, const SolutionEncoding& encoding, const std::string& target) {
  const auto fail = [&](const std::string& reason) {
    throw OutputError("cannot write " + target + ": " + reason);
  };
  const bool binary = isBinary(encoding);
  if (binary && encoding.realBytes != 4 && encoding.realBytes != 8) {
    fail("REAL*" + std::to_string(encoding.realBytes) + " is not a solution file's precision (4 or 8)");
  }
  const std::uint64_t n = solution.values.size();
  if (n == 0) fail("the solution has no points (n_points must be positive)");
  if (n > static_cast<std::uint64_t>(kMaxPoints)) {
    fail(str(n) + " points, more than n_points, a 4-byte integer, holds");
  }
  if (binary && 4 * n * static_cast<std::uint64_t>(encoding.realBytes) > kMaxRecordBytes) {
    fail(str(n) + " points make record 3 longer than a Fortran record marker can say (" +
         str(kMaxRecordBytes) + " bytes)");
  }
  const bool single = binary && encoding.realBytes == 4;
  const auto check = [&](double value, const auto& describe) {
    if (!std::isfinite(value)) fail(describe() + " is " + nonFiniteText(value));
    if (single && std::fabs(value) >= kFloatOverflow) {
      fail(describe() + " is " + realText(value) + ", beyond the range of REAL*4 (" +
           realText(std::numeric_limits<float>::max()) + ")");
    }
  };
  for (int k = 0; k < 4; ++k) check(solution.*kHeader[k], [&] { return std::string(kHeaderNames[k]); });
  for (std::size_t v = 0; v < 4; ++v) {
    for (std::size_t j = 0; j < n; ++j) {
      check(solution.values[j].*kVariables[v],
            [&] { return std::string(kVariableNames[v]) + " at point " + str(j + 1); });
    }
  }
}

/// `value` rounded to the nearest float; checkWritable has refused values that round to infinity, so a
/// value beyond FLT_MAX here is nearer FLT_MAX than the halfway point.
float toFloat(double value) {
  constexpr float kMax = std::numeric_limits<float>::max();
  if (std::fabs(value) > static_cast<double>(kMax)) return value > 0 ? kMax : -kMax;
  return static_cast<float>(value);
}

class BinaryEmitter {
 public:
  BinaryEmitter(TextWriter& out, const SolutionEncoding& encoding)
      : out_(out), bigEndian_(encoding.bigEndian), realBytes_(encoding.realBytes) {}

  void marker(std::uint32_t length) { integer(length); }
  void integer(std::uint32_t value) {
    char bytes[4];
    store(bytes, value, bigEndian_);
    out_.write(std::string_view(bytes, 4));
  }
  void real(double value) {
    char bytes[8];
    if (realBytes_ == 8) {
      store(bytes, std::bit_cast<std::uint64_t>(value), bigEndian_);
    } else {
      store(bytes, std::bit_cast<std::uint32_t>(toFloat(value)), bigEndian_);
    }
    out_.write(std::string_view(bytes, static_cast<std::size_t>(realBytes_)));
  }

 private:
  TextWriter& out_;
  bool bigEndian_;
  int realBytes_;
};

void emitBinary(TextWriter& out, const Solution& solution, const SolutionEncoding& encoding) {
  BinaryEmitter emit(out, encoding);
  const auto n = static_cast<std::uint32_t>(solution.values.size());
  const auto realBytes = static_cast<std::uint32_t>(encoding.realBytes);
  emit.marker(4);
  emit.integer(n);
  emit.marker(4);
  emit.marker(4 * realBytes);
  for (int k = 0; k < 4; ++k) emit.real(solution.*kHeader[k]);
  emit.marker(4 * realBytes);
  emit.marker(4 * n * realBytes);
  for (std::size_t v = 0; v < 4; ++v) {
    for (const Conserved& u : solution.values) emit.real(u.*kVariables[v]);
  }
  emit.marker(4 * n * realBytes);
}

// Line 1: n_points; line 2: fsmach alpha re time; then one value per line, all of rho, then rho*u, rho*v
// and E: the value of variable v (0..3) at point j (1-based) is on line 2 + v * n_points + j.
void emitAscii(TextWriter& out, const Solution& solution) {
  out.writeInt(static_cast<long long>(solution.values.size()));
  out.write('\n');
  for (int k = 0; k < 4; ++k) {
    if (k > 0) out.write(' ');
    out.writeReal(solution.*kHeader[k]);
  }
  out.write('\n');
  for (std::size_t v = 0; v < 4; ++v) {
    for (const Conserved& u : solution.values) {
      out.writeReal(u.*kVariables[v]);
      out.write('\n');
    }
  }
}

void emitSolution(TextWriter& out, const Solution& solution, const SolutionEncoding& encoding) {
  if (isBinary(encoding)) {
    emitBinary(out, solution, encoding);
  } else {
    emitAscii(out, solution);
  }
}

}  // namespace

Solution parseSolution(std::string_view bytes, const std::string& name, ProgressObserver* observer) {
  if (bytes.empty()) throw InputError(name, 0, "the file is empty: a solution file starts with n_points");
  if (bytes.size() >= 4) {
    if (load<std::uint32_t>(bytes.data(), false) == 4)
      return BinaryReader(bytes, name, false, observer).read();
    if (load<std::uint32_t>(bytes.data(), true) == 4) return BinaryReader(bytes, name, true, observer).read();
  }
  const std::string_view start = bytes.substr(0, 4);
  for (const char c : start) {
    if (!isTextByte(c)) failFirstMarker(bytes, name);
  }
  return readAscii(bytes, name, observer);
}

Solution readSolutionFile(const std::string& path, ProgressObserver* observer) {
  const InputText text(path);
  return parseSolution(text.text(), path, observer);
}

std::string formatSolution(const Solution& solution, const SolutionEncoding& encoding) {
  checkWritable(solution, encoding, "the solution");
  const std::size_t values = 4 * solution.values.size() + 4;
  StringWriter out(isBinary(encoding) ? values * static_cast<std::size_t>(encoding.realBytes) + 24
                                      : values * 25 + 16);
  emitSolution(out, solution, encoding);
  return out.take();
}

void writeSolutionFile(const std::string& path, const Solution& solution, const SolutionEncoding& encoding) {
  checkWritable(solution, encoding, path);
  AtomicFileWriter out(path);
  emitSolution(out, solution, encoding);
  out.commit();
}

}  // namespace harley
