#include "domain/CurveIndex.h"

namespace harley {

void CurveIndex::assign(const std::vector<DomainCurve>& curves, std::size_t vertexCount) {
  entries_.assign(vertexCount, {});
  first_.assign(curves.size(), kNoId);
  position_.assign(vertexCount, kNoId);
  positionsValid_.assign(curves.size(), 1);
  for (std::uint32_t k = 0; k < curves.size(); ++k) {
    const std::vector<VertexId>& c = curves[k].vertices;
    const std::size_t n = c.size();
    if (n == 0) continue;
    first_[k] = c.front();
    for (std::size_t p = 0; p < n; ++p) {
      grow(c[p]);
      if (position_.size() <= c[p]) position_.resize(std::size_t(c[p]) + 1, kNoId);
      entries_[c[p]] = {k, c[(p + 1) % n], c[(p + n - 1) % n]};
      position_[c[p]] = static_cast<std::uint32_t>(p);
    }
  }
}

std::uint32_t CurveIndex::segmentCurve(VertexId a, VertexId b, VertexId* first) const {
  if (at(a).next == b) {
    if (first) *first = a;
    return at(a).curve;
  }
  if (at(b).next == a) {
    if (first) *first = b;
    return at(b).curve;
  }
  return kNoId;
}

std::uint32_t CurveIndex::position(VertexId v) const {
  const std::uint32_t k = curve(v);
  if (k == kNoId) return kNoId;
  if (!positionsValid_[k]) {
    std::uint32_t p = 0;
    VertexId x = first_[k];
    do {
      if (position_.size() <= x) position_.resize(std::size_t(x) + 1, kNoId);
      position_[x] = p++;
      x = entries_[x].next;
    } while (x != first_[k] && x != kNoId);
    positionsValid_[k] = 1;
  }
  return position_[v];
}

std::vector<VertexId> CurveIndex::vertices(std::uint32_t k) const {
  std::vector<VertexId> c;
  const VertexId first = first_[k];
  if (first == kNoId) return c;
  VertexId v = first;
  do {
    c.push_back(v);
    v = entries_[v].next;
  } while (v != first && v != kNoId);
  return c;
}

void CurveIndex::writeTo(std::vector<DomainCurve>& curves) const {
  for (std::uint32_t k = 0; k < curves.size() && k < first_.size(); ++k) curves[k].vertices = vertices(k);
}

std::uint32_t CurveIndex::link(VertexId v, VertexId a, VertexId b) {
  VertexId before = kNoId;
  const std::uint32_t k = segmentCurve(a, b, &before);
  if (k == kNoId) return kNoId;
  grow(v);
  const VertexId after = entries_[before].next;
  entries_[v] = {k, after, before};
  entries_[before].next = v;
  entries_[after].previous = v;
  changed(k);
  return k;
}

void CurveIndex::unlink(VertexId v) {
  const Entry e = at(v);
  if (!e.onCurve()) return;
  entries_[e.previous].next = e.next;
  entries_[e.next].previous = e.previous;
  if (first_[e.curve] == v) first_[e.curve] = e.next;
  entries_[v] = {};
  changed(e.curve);
}

void CurveIndex::renumber(VertexId from, VertexId to) {
  const Entry e = at(from);
  grow(to);
  entries_[to] = e;
  if (from < entries_.size()) entries_[from] = {};
  if (!e.onCurve()) return;
  entries_[e.previous].next = to;
  entries_[e.next].previous = to;
  if (first_[e.curve] == from) first_[e.curve] = to;
  changed(e.curve);
}

void CurveIndex::truncate(std::size_t count) {
  if (entries_.size() > count) entries_.resize(count);
  if (position_.size() > count) position_.resize(count);
}

}  // namespace harley
