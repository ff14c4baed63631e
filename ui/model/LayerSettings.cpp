#include "model/LayerSettings.h"

#include <QJsonArray>
#include <algorithm>
#include <cmath>

namespace harley::ui {

pipeline::BoundaryLayerRequest LayerSettings::request(SwapCriterion outer) const {
  pipeline::BoundaryLayerRequest r;
  r.walls = walls;
  if (fromYPlus)
    r.yplus = pipeline::YPlusRequest{yplus, reynolds, refLength};
  else
    r.firstHeight = firstHeight;
  r.growth = growth;
  r.maxLayers = maxLayers;
  r.maxLayersGiven = maxLayers > 0;
  r.thickness = thickness;
  r.thicknessGiven = thickness > 0.0;
  r.fanPerPi = fan;
  r.outerCriterion = outer;
  return r;
}

QJsonObject toJson(const LayerSettings& s) {
  QJsonArray walls;
  for (const std::size_t k : s.walls) walls.append(qint64(k));
  return {{"walls", walls},
          {"height", s.fromYPlus ? "yplus" : "first-height"},
          {"firstHeight", s.firstHeight},
          {"yplus", s.yplus},
          {"reynolds", s.reynolds},
          {"refLength", s.refLength},
          {"growth", s.growth},
          {"maxLayers", qint64(s.maxLayers)},
          {"thickness", s.thickness},
          {"fan", s.fan}};
}

namespace {

double realOf(const QJsonObject& o, const char* key, double fallback) {
  const double v = o.value(key).toDouble(fallback);
  return std::isfinite(v) ? v : fallback;
}

}  // namespace

LayerSettings layerSettingsFrom(const QJsonObject& o) {
  LayerSettings s;
  for (const QJsonValue& v : o.value("walls").toArray())
    if (v.toInteger(0) >= 1) s.walls.push_back(std::size_t(v.toInteger()));
  std::sort(s.walls.begin(), s.walls.end());
  s.walls.erase(std::unique(s.walls.begin(), s.walls.end()), s.walls.end());
  s.fromYPlus = o.value("height").toString() == "yplus";
  s.firstHeight = realOf(o, "firstHeight", s.firstHeight);
  s.yplus = realOf(o, "yplus", s.yplus);
  s.reynolds = realOf(o, "reynolds", s.reynolds);
  s.refLength = realOf(o, "refLength", s.refLength);
  s.growth = realOf(o, "growth", s.growth);
  s.maxLayers = std::size_t(std::clamp<qint64>(o.value("maxLayers").toInteger(0), 0, 1'000'000));
  s.thickness = std::max(0.0, realOf(o, "thickness", s.thickness));
  s.fan = int(std::clamp<qint64>(o.value("fan").toInteger(s.fan), 0, 1000));
  return s;
}

}  // namespace harley::ui
