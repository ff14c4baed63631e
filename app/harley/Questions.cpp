#include "Questions.h"

#include <cstdlib>
#include <istream>
#include <ostream>

namespace harley::cli {

namespace {

// Parses "1.55, 5000" / "0 15000" / ".9"; nullopt when the line holds something that is not a number.
std::optional<std::vector<double>> numbers(const std::string& line) {
  std::vector<double> values;
  const char* p = line.c_str();
  while (*p) {
    if (*p == ' ' || *p == '\t' || *p == ',' || *p == '\r') {
      ++p;
      continue;
    }
    if (*p == '/') return std::vector<double>{};  // HARLEY's "take the default"
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) return std::nullopt;
    values.push_back(v);
    p = end;
  }
  return values;
}

}  // namespace

std::vector<double> Questions::ask(const std::string& prompt) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    out_ << prompt << " " << std::flush;
    std::string line;
    if (!std::getline(in_, line)) {
      out_ << "/\n";  // no answer: the default, shown as HARLEY's "/"
      return {};
    }
    if (echo_) out_ << line << "\n";  // a script's answer, shown as if typed
    if (const auto v = numbers(line)) return *v;
    out_ << "(please answer with numbers, or / for the default)\n";
  }
  return {};
}

}  // namespace harley::cli
