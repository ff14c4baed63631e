#include "LayerOptions.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <sstream>

#include "pipeline/LayerReport.h"
#include "util/Errors.h"

namespace harley::cli {

namespace {

double numberOf(const std::string& arg, const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0' || !std::isfinite(x))
    throw UsageError("option " + arg + " takes a number, not \"" + v + "\"");
  return x;
}

std::vector<std::size_t> curveList(const std::string& v) {
  std::vector<std::size_t> curves;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = v.find(',', from);
    const std::string item = v.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    char* end = nullptr;
    const long k = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || end == item.c_str() || *end != '\0' || k < 0)
      throw UsageError("--layers takes curve numbers K[,K...], not \"" + v + "\"");
    curves.push_back(static_cast<std::size_t>(k));
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  return curves;
}

std::size_t wholeNumber(const char* option, double x) {
  if (x != std::floor(x) || x < 0 || x > 1e6) {
    std::ostringstream m;
    m << option << " " << x << ": a whole number from 0 to 10^6 is needed";
    throw ImpossibleRequest(m.str());
  }
  return static_cast<std::size_t>(x);
}

}  // namespace

bool parseLayerOption(const std::string& arg, const std::function<std::string(const char*)>& value,
                      CommandLine& cl) {
  if (arg == "--layers") {
    cl.layerWalls = curveList(value("wall curve numbers K[,K...]"));
    cl.layersGiven = true;
    return true;
  }
  std::optional<double>* slot = arg == "--first-height"      ? &cl.firstHeight
                                : arg == "--yplus"           ? &cl.yplus
                                : arg == "--reynolds"        ? &cl.reynolds
                                : arg == "--ref-length"      ? &cl.refLength
                                : arg == "--growth"          ? &cl.growth
                                : arg == "--layer-thickness" ? &cl.layerThickness
                                : arg == "--max-layers"      ? &cl.maxLayers
                                : arg == "--fan"             ? &cl.fan
                                                             : nullptr;
  if (!slot) return false;
  *slot = numberOf(arg, value("a number"));
  return true;
}

std::string layerMisuse(const CommandLine& cl) {
  const bool any = cl.firstHeight || cl.yplus || cl.reynolds || cl.refLength || cl.growth ||
                   cl.layerThickness || cl.maxLayers || cl.fan;
  if (any && !cl.layersGiven)
    return "the boundary layer options (--first-height, --yplus, --growth, ...) need --layers K[,K...]";
  if (cl.layersGiven && (cl.adapt || !cl.inputGrid.empty()))
    return "--layers grows boundary layers on a domain read with -i";
  return "";
}

pipeline::BoundaryLayerRequest layerRequestOf(const CommandLine& cl, SwapCriterion outerCriterion) {
  pipeline::BoundaryLayerRequest r;
  r.walls = cl.layerWalls;
  r.firstHeight = cl.firstHeight;
  if (cl.yplus) {
    if (!cl.reynolds) throw ImpossibleRequest("--yplus needs the Reynolds number: --reynolds RE");
    r.yplus = pipeline::YPlusRequest{*cl.yplus, *cl.reynolds, cl.refLength.value_or(1.0)};
  } else if (cl.reynolds || cl.refLength) {
    throw ImpossibleRequest("--reynolds and --ref-length give the first height with --yplus Y");
  }
  if (cl.growth) r.growth = *cl.growth;
  if (cl.layerThickness) {
    r.thickness = *cl.layerThickness;
    r.thicknessGiven = true;
  }
  if (cl.maxLayers) {
    r.maxLayers = wholeNumber("--max-layers", *cl.maxLayers);
    r.maxLayersGiven = true;
  }
  if (cl.fan) r.fanPerPi = static_cast<int>(wholeNumber("--fan", *cl.fan));
  r.outerCriterion = outerCriterion;
  return r;
}

void printLayers(const pipeline::BoundaryLayerOutcome& outcome, std::ostream& out) {
  out << pipeline::layerReport(outcome);
}

const char* layerUsageText() {
  return "    --layers K[,K...]      boundary layers of stretched cells on wall curves K (from 1)\n"
         "    --first-height H       the first layer's height (the wall to its first point)\n"
         "    --yplus Y              or the first height from y+: y = Y L / (RE sqrt(Cf / 2)),\n"
         "    --reynolds RE          Cf = (2 log10 RE - 0.65)^-2.3 (flat plate), with the Reynolds\n"
         "    --ref-length L         number RE and the reference length L     <default:L=1>\n"
         "    --growth R             layer j is H R^j high (R >= 1)          <default:1.2>\n"
         "    --max-layers N         at most N layers per wall point\n"
         "    --layer-thickness T    at most T thick (an error where a gap holds the layer below it)\n"
         "    --fan N                N fan cells per pi at convex corners and trailing edges\n"
         "                           (0: none)                               <default:12>\n"
         "                           (each front also stops where its next layer would be as high as\n"
         "                           the outer size, the size field or the wall's spacing; where it\n"
         "                           would fold a cell or meet another front or a curve; and one layer\n"
         "                           above a neighbour; the outer region is refined as asked)\n";
}

}  // namespace harley::cli
