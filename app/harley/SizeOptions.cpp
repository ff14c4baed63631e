#include "SizeOptions.h"

#include <cmath>
#include <cstdlib>
#include <ostream>
#include <sstream>
#include <vector>

#include "size/BuildSizeField.h"
#include "util/Errors.h"

namespace harley::cli {

namespace {

// Splits at every `sep`.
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

// A number of any sign (its range is the run's to check, so that the message can name the whole option).
double number(const std::string& text, const std::string& option, const std::string& form) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(x))
    throw UsageError(option + " takes " + form + ", and \"" + text + "\" is not a number");
  return x;
}

SizeAttractor parseAttractor(const std::string& v) {
  const std::string form = "curve:K:HMIN:D1:HMAX:D2 or point:X,Y:HMIN:D1:HMAX:D2";
  const std::vector<std::string> f = split(v, ':');
  if (f.size() != 6 || (f[0] != "curve" && f[0] != "point"))
    throw UsageError("--attractor takes " + form + ", not \"" + v + "\"");
  SizeAttractor a;
  if (f[0] == "curve") {
    const double k = number(f[1], "--attractor", form);
    if (k < 1 || k != std::floor(k) || k > 1e9)
      throw UsageError("--attractor " + v + ": the curve is a whole number from 1, not \"" + f[1] + "\"");
    a.kind = SizeAttractor::Kind::Curve;
    a.curve = static_cast<std::size_t>(k);
  } else {
    const std::vector<std::string> xy = split(f[1], ',');
    if (xy.size() != 2) throw UsageError("--attractor takes " + form + ", not \"" + v + "\"");
    a.kind = SizeAttractor::Kind::Point;
    a.point = {number(xy[0], "--attractor", form), number(xy[1], "--attractor", form)};
  }
  a.sizeMin = number(f[2], "--attractor", form);
  a.distMin = number(f[3], "--attractor", form);
  a.sizeMax = number(f[4], "--attractor", form);
  a.distMax = number(f[5], "--attractor", form);
  return a;
}

SizeBox parseBox(const std::string& v) {
  const std::string form = "X0,Y0,X1,Y1:H:W";
  const std::vector<std::string> f = split(v, ':');
  if (f.size() != 3) throw UsageError("--size-box takes " + form + ", not \"" + v + "\"");
  const std::vector<std::string> corners = split(f[0], ',');
  if (corners.size() != 4) throw UsageError("--size-box takes " + form + ", not \"" + v + "\"");
  SizeBox b;
  b.x0 = number(corners[0], "--size-box", form);
  b.y0 = number(corners[1], "--size-box", form);
  b.x1 = number(corners[2], "--size-box", form);
  b.y1 = number(corners[3], "--size-box", form);
  b.size = number(f[1], "--size-box", form);
  b.width = number(f[2], "--size-box", form);
  return b;
}

CurveSpacing parseCurveSpacing(const std::string& v) {
  const std::string form = "K:H or K:curvature:N";
  const std::vector<std::string> f = split(v, ':');
  if (f.size() != 2 && !(f.size() == 3 && f[1] == "curvature"))
    throw UsageError("--curve-spacing takes " + form + ", not \"" + v + "\"");
  CurveSpacing s;
  const double k = number(f[0], "--curve-spacing", form);
  if (k < 1 || k != std::floor(k) || k > 1e9)
    throw UsageError("--curve-spacing " + v + ": the curve is a whole number from 1, not \"" + f[0] + "\"");
  s.curve = static_cast<std::size_t>(k);
  if (f.size() == 2) {
    s.kind = CurveSpacing::Kind::Uniform;
    s.spacing = number(f[1], "--curve-spacing", form);
  } else {
    s.kind = CurveSpacing::Kind::Curvature;
    s.pointsPerRadian = number(f[2], "--curve-spacing", form);
  }
  return s;
}

}  // namespace

bool parseSizeOption(const std::string& arg, const std::function<std::string(const char*)>& value,
                     CommandLine& cl) {
  SizeSpec& spec = cl.size;
  if (arg == "--size-max") {
    spec.sizeMax = number(value("a size"), arg, "a size");
  } else if (arg == "--size-min") {
    spec.sizeMin = number(value("a size"), arg, "a size");
  } else if (arg == "--grading") {
    spec.grading = number(value("a ratio of at least 1"), arg, "a ratio of at least 1");
    spec.gradingGiven = true;
  } else if (arg == "--attractor") {
    spec.attractors.push_back(parseAttractor(value("curve:K:HMIN:D1:HMAX:D2")));
  } else if (arg == "--size-box") {
    spec.boxes.push_back(parseBox(value("X0,Y0,X1,Y1:H:W")));
  } else if (arg == "--curve-spacing") {
    spec.curveSpacing.push_back(parseCurveSpacing(value("K:H or K:curvature:N")));
  } else if (arg == "--size-expr") {
    spec.expressions.push_back(value("an expression of x and y"));
  } else {
    return false;
  }
  return true;
}

std::string sizeMisuse(const CommandLine& cl) {
  if (cl.size.empty() && !cl.size.gradingGiven && cl.size.curveSpacing.empty()) return "";
  if (cl.adapt || !cl.inputGrid.empty())
    return "the size field options (--size-max, --attractor, --curve-spacing, ...) refine a domain read with "
           "-i";
  if (cl.size.empty() && !cl.size.gradingGiven) return "";
  if (cl.size.empty())
    return "--grading grades a size field: give its parts too (--size-max, --attractor, ...)";
  return "";
}

std::shared_ptr<const GradedSizeField> sizeFieldFor(const CommandLine& cl, const Domain& domain,
                                                    std::ostream& out) {
  if (cl.size.empty()) return nullptr;
  std::shared_ptr<const GradedSizeField> field = buildSizeField(cl.size, domain);
  out << "Size field: min " << field->smallest() << ", max " << field->largest() << ", grading "
      << field->ratio() << "\n";
  return field;
}

PointInput withCurveSpacing(const CommandLine& cl, const PointInput& input, std::ostream& out) {
  PointInput spaced = input;
  for (const CurveSpacing& s : cl.size.curveSpacing) {
    if (s.curve > input.curves.size()) {
      std::ostringstream m;
      m << "--curve-spacing " << s.curve << ":";
      if (s.kind == CurveSpacing::Kind::Uniform)
        m << s.spacing;
      else
        m << "curvature:" << s.pointsPerRadian;
      m << ": there is no curve " << s.curve << " (the input has " << input.curves.size() << " curves)";
      throw ImpossibleRequest(m.str());
    }
    InputCurve& curve = spaced.curves[s.curve - 1];
    const std::size_t before = curve.points.size();
    curve.points = resampleCurve(curve.points, s, cl.cornerAngle.value_or(kDefaultCornerAngle));
    // A resampled point has no line of its own: it takes the curve's first line, for messages.
    curve.lines.assign(curve.points.size(), curve.lines.empty() ? 0 : curve.lines.front());
    out << "Curve " << s.curve << " resampled: " << before << " -> " << curve.points.size() << " points\n";
  }
  return spaced;
}

const char* sizeUsageText() {
  return "    --size-max H           size field: no size above H   <default: the longer side of\n"
         "                           the curves' bounding box>\n"
         "    --size-min H           size field: no size below H, whatever the other parts say\n"
         "    --attractor curve:K:HMIN:D1:HMAX:D2   size HMIN within D1 of curve K, HMAX beyond D2,\n"
         "                           linear between (also point:X,Y:HMIN:D1:HMAX:D2); repeatable\n"
         "    --size-box X0,Y0,X1,Y1:H:W   size H inside the box, growing to the maximum over W\n"
         "    --size-expr \"EXPR\"     size as a muParser expression of x and y; repeatable\n"
         "    --curve-spacing K:H    resample curve K before meshing: segments of about H between its\n"
         "                           corners (kept); K:curvature:N puts about N points per radian of\n"
         "                           turning instead; repeatable\n"
         "    --grading R            size field: neighbouring sizes differ by at most the ratio R,\n"
         "                           |h(p) - h(q)| <= (R - 1) |p - q|            <default:1.2>\n"
         "                           (the parts combine by minimum; refinement splits cells until\n"
         "                           their longest edge is at most 1.4 h at their centroid, with\n"
         "                           --min-angle or --max-ar at once if given, up to --max-cells)\n";
}

}  // namespace harley::cli
