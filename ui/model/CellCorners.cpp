#include "model/CellCorners.h"

#include <QDataStream>
#include <QFile>
#include <QSaveFile>
#include <algorithm>
#include <unordered_map>

namespace harley::ui {

namespace {

constexpr quint32 kMagic = 0x48434331;  // "HCC1"

// The three corners in increasing order, as one key.
struct CornerKey {
  std::array<std::uint32_t, 3> sorted;
  bool operator==(const CornerKey&) const = default;
};

CornerKey keyOf(std::array<std::uint32_t, 3> c) {
  std::sort(c.begin(), c.end());
  return {c};
}

struct CornerKeyHash {
  std::size_t operator()(const CornerKey& k) const {
    std::size_t h = k.sorted[0];
    h = h * 0x9E3779B97F4A7C15ull ^ k.sorted[1];
    return h * 0x9E3779B97F4A7C15ull ^ k.sorted[2];
  }
};

}  // namespace

CellCorners cellCornersAsGridPoints(const Mesh& mesh, const std::vector<VertexId>& meshVertexOfGridPoint) {
  std::vector<std::uint32_t> gridPointOf(mesh.vertexCount(), kNoId);
  for (std::size_t g = 0; g < meshVertexOfGridPoint.size(); ++g)
    if (meshVertexOfGridPoint[g] < gridPointOf.size())
      gridPointOf[meshVertexOfGridPoint[g]] = std::uint32_t(g);
  CellCorners corners;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    const Triangle& T = mesh.triangle(t);
    corners.push_back({gridPointOf[T.v[0]], gridPointOf[T.v[1]], gridPointOf[T.v[2]]});
  }
  return corners;
}

QString writeCellCorners(const QString& path, const CellCorners& corners) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    return QStringLiteral("%1: cannot write (%2)").arg(path, file.errorString());
  QDataStream out(&file);
  out << kMagic << quint64(corners.size());
  for (const auto& c : corners) out << c[0] << c[1] << c[2];
  if (out.status() != QDataStream::Ok || !file.commit())
    return QStringLiteral("%1: cannot write (%2)").arg(path, file.errorString());
  return {};
}

CellCorners readCellCorners(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  QDataStream in(&file);
  quint32 magic = 0;
  quint64 count = 0;
  in >> magic >> count;
  if (magic != kMagic || count > quint64(file.size()) / 12) return {};
  CellCorners corners(count);
  for (auto& c : corners) in >> c[0] >> c[1] >> c[2];
  if (in.status() != QDataStream::Ok) return {};
  return corners;
}

void turnCellsToCorners(Mesh& mesh, const CellCorners& corners) {
  std::unordered_map<CornerKey, std::uint32_t, CornerKeyHash> first;
  first.reserve(corners.size());
  for (const auto& c : corners) first.emplace(keyOf(c), c[0]);
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    Triangle& T = mesh.triangle(t);
    const auto found = first.find(keyOf({T.v[0], T.v[1], T.v[2]}));
    if (found == first.end()) continue;
    const int k = T.indexOf(found->second);
    if (k <= 0) continue;
    // Corner i moves to (i - k) mod 3, with the neighbour and the constraint across from it.
    const Triangle before = T;
    const std::uint8_t flags = mesh.flags(t);
    std::uint8_t turned = flags & ~std::uint8_t(7);
    for (int i = 0; i < 3; ++i) {
      const int from = (i + k) % 3;
      T.v[i] = before.v[from];
      T.n[i] = before.n[from];
      if ((flags >> from) & 1u) turned |= std::uint8_t(1u << i);
    }
    mesh.setFlags(t, turned);
  }
}

}  // namespace harley::ui
