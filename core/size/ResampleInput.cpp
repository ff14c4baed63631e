#include "size/ResampleInput.h"

#include "size/SizeSpec.h"
#include "util/Errors.h"

namespace harley {

PointInput resampleInputCurves(const PointInput& input, const std::vector<CurveSpacing>& spacings,
                               double cornerAngle, std::vector<CurveResampled>* done) {
  PointInput spaced = input;
  for (const CurveSpacing& s : spacings) {
    if (s.curve == 0 || s.curve > input.curves.size())
      throw ImpossibleRequest("--curve-spacing " + curveSpacingText(s) + ": there is no curve " +
                              std::to_string(s.curve) + " (the input has " +
                              std::to_string(input.curves.size()) + " curves)");
    InputCurve& curve = spaced.curves[s.curve - 1];
    const std::size_t before = curve.points.size();
    curve.points = resampleCurve(curve.points, s, cornerAngle);
    curve.lines.assign(curve.points.size(), curve.lines.empty() ? 0 : curve.lines.front());
    if (done) done->push_back({s.curve, before, curve.points.size()});
  }
  return spaced;
}

}  // namespace harley
