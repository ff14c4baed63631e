#include "size/SizeSpecText.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <istream>
#include <sstream>
#include <utility>
#include <vector>

#include "io/AtomicFile.h"
#include "util/Errors.h"

namespace harley {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts(1);
  for (char c : s) {
    if (c == sep)
      parts.emplace_back();
    else
      parts.back() += c;
  }
  return parts;
}

// A number of any sign (its range is validateSizeSpec's to check, so that the message can name the whole
// option).
double number(const std::string& text, const std::string& option, const std::string& form) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(x))
    throw SizeTextError(option + " takes " + form + ", and \"" + text + "\" is not a number");
  return x;
}

std::size_t curveNumber(const std::string& text, const std::string& option, const std::string& value,
                        const std::string& form) {
  const double k = number(text, option, form);
  if (k < 1 || k != std::floor(k) || k > 1e9)
    throw SizeTextError(option + " " + value + ": the curve is a whole number from 1, not \"" + text + "\"");
  return static_cast<std::size_t>(k);
}

// A part's value cut into its fields on ':', read for the option it is given to: every message names the
// option and the form it takes ("--size-box takes X0,Y0,X1,Y1:H:W, not ...").
class PartFields {
 public:
  PartFields(std::string option, std::string value, std::string form)
      : option_(std::move(option)),
        value_(std::move(value)),
        form_(std::move(form)),
        f_(split(value_, ':')) {}

  std::size_t size() const { return f_.size(); }
  const std::string& operator[](std::size_t k) const { return f_[k]; }
  /// The value is not of the form.
  [[noreturn]] void malformed() const {
    throw SizeTextError(option_ + " takes " + form_ + ", not \"" + value_ + "\"");
  }
  /// Field k as a number.
  double number(std::size_t k) const { return harley::number(f_[k], option_, form_); }
  /// Field k as `count` numbers separated by ',' (another count: malformed).
  std::vector<double> numbers(std::size_t k, std::size_t count) const {
    const std::vector<std::string> parts = split(f_[k], ',');
    if (parts.size() != count) malformed();
    std::vector<double> out;
    for (const std::string& p : parts) out.push_back(harley::number(p, option_, form_));
    return out;
  }
  /// Field k as a curve number (1-based).
  std::size_t curve(std::size_t k) const { return curveNumber(f_[k], option_, value_, form_); }

 private:
  std::string option_, value_, form_;
  std::vector<std::string> f_;
};

SizeAttractor parseAttractor(const std::string& v) {
  const PartFields f("--attractor", v, "curve:K:HMIN:D1:HMAX:D2 or point:X,Y:HMIN:D1:HMAX:D2");
  if (f.size() != 6 || (f[0] != "curve" && f[0] != "point")) f.malformed();
  SizeAttractor a;
  if (f[0] == "curve") {
    a.kind = SizeAttractor::Kind::Curve;
    a.curve = f.curve(1);
  } else {
    const std::vector<double> xy = f.numbers(1, 2);
    a.kind = SizeAttractor::Kind::Point;
    a.point = {xy[0], xy[1]};
  }
  a.sizeMin = f.number(2);
  a.distMin = f.number(3);
  a.sizeMax = f.number(4);
  a.distMax = f.number(5);
  return a;
}

SizeBox parseBox(const std::string& v) {
  const PartFields f("--size-box", v, "X0,Y0,X1,Y1:H:W");
  if (f.size() != 3) f.malformed();
  const std::vector<double> corners = f.numbers(0, 4);
  SizeBox b;
  b.x0 = corners[0];
  b.y0 = corners[1];
  b.x1 = corners[2];
  b.y1 = corners[3];
  b.size = f.number(1);
  b.width = f.number(2);
  return b;
}

SizeDisc parseDisc(const std::string& v) {
  const PartFields f("--size-disc", v, "X,Y,R:H:W");
  if (f.size() != 3) f.malformed();
  const std::vector<double> centre = f.numbers(0, 3);
  SizeDisc d;
  d.x = centre[0];
  d.y = centre[1];
  d.radius = centre[2];
  d.size = f.number(1);
  d.width = f.number(2);
  return d;
}

CurveSpacing parseCurveSpacing(const std::string& v) {
  const PartFields f("--curve-spacing", v, "K:H or K:curvature:N");
  if (f.size() != 2 && !(f.size() == 3 && f[1] == "curvature")) f.malformed();
  CurveSpacing s;
  s.curve = f.curve(0);
  if (f.size() == 2) {
    s.kind = CurveSpacing::Kind::Uniform;
    s.spacing = f.number(1);
  } else {
    s.kind = CurveSpacing::Kind::Curvature;
    s.pointsPerRadian = f.number(2);
  }
  return s;
}

constexpr const char* kHeader = "harley-size-field 1";

std::string trimmed(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

}  // namespace

bool isSizeOption(const std::string& name) {
  return name == "size-max" || name == "size-min" || name == "grading" || name == "attractor" ||
         name == "size-box" || name == "size-disc" || name == "size-expr" || name == "curve-spacing" ||
         name == "size-smoothing";
}

void applySizeOption(const std::string& name, const std::string& value, SizeSpec& spec) {
  if (name == "size-max") {
    spec.sizeMax = number(value, "--size-max", "a size");
  } else if (name == "size-min") {
    spec.sizeMin = number(value, "--size-min", "a size");
  } else if (name == "grading") {
    spec.grading = number(value, "--grading", "a ratio of at least 1");
    spec.gradingGiven = true;
  } else if (name == "attractor") {
    spec.attractors.push_back(parseAttractor(value));
  } else if (name == "size-box") {
    spec.boxes.push_back(parseBox(value));
  } else if (name == "size-disc") {
    spec.discs.push_back(parseDisc(value));
  } else if (name == "size-expr") {
    spec.expressions.push_back(value);
  } else if (name == "curve-spacing") {
    spec.curveSpacing.push_back(parseCurveSpacing(value));
  } else if (name == "size-smoothing") {
    const double n = number(value, "--size-smoothing", "a number of sweeps (0: none)");
    if (n != std::floor(n) || std::abs(n) > 1e9)
      throw SizeTextError("--size-smoothing takes a whole number of sweeps (0: none), not \"" + value + "\"");
    spec.smoothingSweeps = static_cast<int>(n);
  } else {
    throw std::logic_error("applySizeOption: not a size option: " + name);
  }
}

void mergeSizeSpec(SizeSpec& spec, const SizeSpec& more) {
  if (more.sizeMax) spec.sizeMax = more.sizeMax;
  if (more.sizeMin) spec.sizeMin = more.sizeMin;
  if (more.smoothingSweeps) spec.smoothingSweeps = more.smoothingSweeps;
  if (more.gradingGiven) {
    spec.grading = more.grading;
    spec.gradingGiven = true;
  }
  spec.attractors.insert(spec.attractors.end(), more.attractors.begin(), more.attractors.end());
  spec.boxes.insert(spec.boxes.end(), more.boxes.begin(), more.boxes.end());
  spec.discs.insert(spec.discs.end(), more.discs.begin(), more.discs.end());
  spec.areaRegions.insert(spec.areaRegions.end(), more.areaRegions.begin(), more.areaRegions.end());
  spec.expressions.insert(spec.expressions.end(), more.expressions.begin(), more.expressions.end());
  spec.curveSpacing.insert(spec.curveSpacing.end(), more.curveSpacing.begin(), more.curveSpacing.end());
}

void applySizeLine(const std::string& line, SizeSpec& spec) {
  const std::string text = trimmed(line);
  const std::size_t space = text.find_first_of(" \t");
  const std::string name = text.substr(0, space);
  const std::string value = space == std::string::npos ? "" : trimmed(text.substr(space));
  if (!isSizeOption(name))
    throw SizeTextError("unknown part \"" + name +
                        "\" (size-max, size-min, attractor, size-box, size-disc, size-expr, curve-spacing, "
                        "grading, size-smoothing)");
  if (value.empty()) throw SizeTextError(name + " needs a value after it");
  applySizeOption(name, value, spec);
}

SizeSpec readSizeFieldFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the size-field file");
  return readSizeField(in, path);
}

SizeSpec parseSizeFieldText(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  return readSizeField(in, name);
}

SizeSpec readSizeField(std::istream& in, const std::string& path) {
  SizeSpec spec;
  std::string line;
  std::size_t number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string text = trimmed(line);
    if (text.empty() || text[0] == '#') continue;
    if (!header) {
      if (text != kHeader)
        throw InputError(path, number, "a size-field file starts with \"" + std::string(kHeader) + "\"");
      header = true;
      continue;
    }
    try {
      applySizeLine(text, spec);
    } catch (const SizeTextError& e) {
      throw InputError(path, number, e.what());
    }
  }
  if (!header)
    throw InputError(path, number, "a size-field file starts with \"" + std::string(kHeader) + "\"");
  return spec;
}

std::string sizeFieldText(const SizeSpec& spec) {
  std::string out = std::string(kHeader) + "\n";
  // The shortest text that reads back as the same double (as io/SolverMeshText's writers put reals): the
  // Size panel shows these lines, and 0.1 reads better than 0.10000000000000001.
  const auto real = [&out](double x) {
    char digits[32];
    out.append(digits, std::to_chars(digits, digits + sizeof digits, x).ptr);
  };
  // Reals one after the other, each after its separator ("" before the first): a part's value.
  const auto reals = [&](std::initializer_list<std::pair<const char*, double>> fields) {
    for (const auto& [separator, x] : fields) {
      out += separator;
      real(x);
    }
  };
  if (spec.sizeMax) {
    out += "size-max ";
    real(*spec.sizeMax);
    out += "\n";
  }
  if (spec.sizeMin) {
    out += "size-min ";
    real(*spec.sizeMin);
    out += "\n";
  }
  for (const SizeAttractor& a : spec.attractors) {
    out += "attractor ";
    if (a.kind == SizeAttractor::Kind::Curve) {
      out += "curve:" + std::to_string(a.curve);
    } else {
      reals({{"point:", a.point.x}, {",", a.point.y}});
    }
    reals({{":", a.sizeMin}, {":", a.distMin}, {":", a.sizeMax}, {":", a.distMax}});
    out += "\n";
  }
  for (const SizeBox& b : spec.boxes) {
    reals({{"size-box ", b.x0}, {",", b.y0}, {",", b.x1}, {",", b.y1}, {":", b.size}, {":", b.width}});
    out += "\n";
  }
  for (const SizeDisc& d : spec.discs) {
    reals({{"size-disc ", d.x}, {",", d.y}, {",", d.radius}, {":", d.size}, {":", d.width}});
    out += "\n";
  }
  for (const std::string& e : spec.expressions) out += "size-expr " + e + "\n";
  for (const CurveSpacing& c : spec.curveSpacing) {
    out += "curve-spacing " + std::to_string(c.curve) + ":";
    if (c.kind == CurveSpacing::Kind::Uniform) {
      real(c.spacing);
    } else {
      out += "curvature:";
      real(c.pointsPerRadian);
    }
    out += "\n";
  }
  if (spec.gradingGiven) {
    out += "grading ";
    real(spec.grading);
    out += "\n";
  }
  if (spec.smoothingSweeps) out += "size-smoothing " + std::to_string(*spec.smoothingSweeps) + "\n";
  return out;
}

void writeSizeFieldFile(const std::string& path, const SizeSpec& spec) {
  AtomicFileWriter file(path);
  file.write(sizeFieldText(spec));
  file.commit();
}

}  // namespace harley
