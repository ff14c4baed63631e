#pragma once
// The manual's terminal questions ("Enter max AR and max cells:", ...), asked on an input stream. "/", an
// empty line or the end of the input mean the default, as in HARLEY, so a script with no input never waits.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace harley::cli {

class Questions {
 public:
  /// With `echo`, answers are printed after their question (for input that is not a terminal, whose
  /// answers would otherwise not appear in the transcript).
  Questions(std::istream& in, std::ostream& out, bool echo) : in_(in), out_(out), echo_(echo) {}
  /// Asks `prompt` and returns the numbers answered (empty for the default). Numbers may be separated by
  /// spaces or commas; an answer that is not numbers is asked once more, then taken as the default.
  std::vector<double> ask(const std::string& prompt);

 private:
  std::istream& in_;
  std::ostream& out_;
  bool echo_;
};

}  // namespace harley::cli
