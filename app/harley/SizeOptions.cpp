#include "SizeOptions.h"

#include <cmath>
#include <cstdlib>
#include <ostream>
#include <sstream>
#include <vector>

#include "size/BuildSizeField.h"
#include "size/EdgeSizeRatios.h"
#include "size/ResampleInput.h"
#include "size/SizeSpecText.h"
#include "util/Errors.h"

namespace harley::cli {

bool parseSizeOption(const std::string& arg, const std::function<std::string(const char*)>& value,
                     CommandLine& cl) {
  if (arg == "--size-field") {
    cl.sizeFieldFile = value("a size-field file name");
    return true;
  }
  if (!arg.starts_with("--") || !isSizeOption(arg.substr(2))) return false;
  const std::string v = value("a value (harley --help shows its form)");
  try {
    applySizeOption(arg.substr(2), v, cl.size);
  } catch (const SizeTextError& e) {
    throw UsageError(e.what());
  }
  return true;
}

CommandLine withSizeFieldFile(const CommandLine& cl) {
  if (cl.sizeFieldFile.empty()) return cl;
  CommandLine merged = cl;
  merged.size = readSizeFieldFile(cl.sizeFieldFile);
  mergeSizeSpec(merged.size, cl.size);  // the flags' parts come after the file's, their scalars win
  return merged;
}

std::string sizeMisuse(const CommandLine& cl) {
  if (cl.size.empty() && !cl.size.gradingGiven && !cl.size.smoothingSweeps && cl.size.curveSpacing.empty() &&
      cl.sizeFieldFile.empty())
    return "";
  if (cl.adapt || !cl.inputGrid.empty())
    return "the size field options (--size-max, --attractor, --curve-spacing, ...) refine a domain read with "
           "-i";
  if (cl.size.empty() && !cl.size.gradingGiven && !cl.size.smoothingSweeps) return "";
  if (cl.size.empty() && cl.sizeFieldFile.empty())
    return cl.size.gradingGiven
               ? "--grading grades a size field: give its parts too (--size-max, --attractor, ...)"
               : "--size-smoothing smooths a mesh refined to a size field: give its parts too (--size-max, "
                 "--attractor, ...)";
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

void printSizeShare(const Mesh& mesh, const SizeField& field, std::ostream& out) {
  const EdgeSizeRatios r = edgeSizeRatios(mesh, field);
  std::ostringstream share;
  share.setf(std::ios::fixed);
  share.precision(1);
  share << 100.0 * r.share();
  out << "Edges within [" << kSizeWindowLow << ", " << kSizeWindowHigh << "] of their size: " << share.str()
      << "% of " << r.ratios.size() << "\n";
}

PointInput withCurveSpacing(const CommandLine& cl, const PointInput& input, std::ostream& out) {
  std::vector<CurveResampled> done;
  PointInput spaced =
      resampleInputCurves(input, cl.size.curveSpacing, cl.cornerAngle.value_or(kDefaultCornerAngle), &done);
  for (const CurveResampled& c : done)
    out << "Curve " << c.curve << " resampled: " << c.before << " -> " << c.after << " points\n";
  return spaced;
}

const char* sizeUsageText() {
  return "    --size-max H           size field: no size above H   <default: the longer side of\n"
         "                           the curves' bounding box>\n"
         "    --size-min H           size field: no size below H, whatever the other parts say\n"
         "    --attractor curve:K:HMIN:D1:HMAX:D2   size HMIN within D1 of curve K, HMAX beyond D2,\n"
         "                           linear between (also point:X,Y:HMIN:D1:HMAX:D2); repeatable\n"
         "    --size-box X0,Y0,X1,Y1:H:W   size H inside the box, growing to the maximum over W;\n"
         "                           repeatable\n"
         "    --size-disc X,Y,R:H:W  size H within R of (X,Y), growing to the maximum over W;\n"
         "                           repeatable\n"
         "    --size-expr \"EXPR\"     size as a muParser expression of x and y; repeatable\n"
         "    --curve-spacing K:H    resample curve K before meshing: segments of about H between its\n"
         "                           corners (kept); K:curvature:N puts about N points per radian of\n"
         "                           turning instead; repeatable\n"
         "    --size-field FILE      the size field's parts from FILE (docs/formats.md), before any\n"
         "                           given as flags\n"
         "    --grading R            size field: neighbouring sizes differ by at most the ratio R,\n"
         "                           |h(p) - h(q)| <= (R - 1) |p - q|            <default:1.2>\n"
         "                           (the parts combine by minimum; refinement splits cells until\n"
         "                           their longest edge is at most 1.4 h at their centroid, with\n"
         "                           --min-angle or --max-ar at once if given, up to --max-cells)\n"
         "    --size-smoothing N     sweeps of the size smoothing after refinement to a size field,\n"
         "                           which brings neighbouring cells within the grading (0: none,\n"
         "                           the fastest)                                <default:3>\n";
}

}  // namespace harley::cli
