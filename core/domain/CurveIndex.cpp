#include "domain/CurveIndex.h"

namespace harley {

CurveIndex::Entry& CurveIndex::slot(VertexId v) {
  if (sparse_) return sparseEntries_[v];
  grow(v);
  return entries_[v];
}

void CurveIndex::clear(VertexId v) {
  if (sparse_)
    sparseEntries_.erase(v);
  else if (v < entries_.size())
    entries_[v] = {};
}

void CurveIndex::setPosition(VertexId v, std::uint32_t p) const {
  if (sparse_) {
    sparsePosition_[v] = p;
    return;
  }
  if (position_.size() <= v) position_.resize(std::size_t(v) + 1, kNoId);
  position_[v] = p;
}

void CurveIndex::assign(const std::vector<DomainCurve>& curves, std::size_t vertexCount) {
  entries_.clear();
  sparseEntries_.clear();
  position_.clear();
  sparsePosition_.clear();
  if (!sparse_) {
    entries_.assign(vertexCount, {});
    position_.assign(vertexCount, kNoId);
  }
  first_.assign(curves.size(), kNoId);
  positionsValid_.assign(curves.size(), 1);
  for (std::uint32_t k = 0; k < curves.size(); ++k) {
    const std::vector<VertexId>& c = curves[k].vertices;
    const std::size_t n = c.size();
    if (n == 0) continue;
    first_[k] = c.front();
    for (std::size_t p = 0; p < n; ++p) {
      slot(c[p]) = {k, c[(p + 1) % n], c[(p + n - 1) % n]};
      setPosition(c[p], static_cast<std::uint32_t>(p));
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
      setPosition(x, p++);
      x = at(x).next;
    } while (x != first_[k] && x != kNoId);
    positionsValid_[k] = 1;
  }
  if (sparse_) return sparsePosition_.at(v);
  return position_[v];
}

std::vector<VertexId> CurveIndex::vertices(std::uint32_t k) const {
  std::vector<VertexId> c;
  const VertexId first = first_[k];
  if (first == kNoId) return c;
  VertexId v = first;
  do {
    c.push_back(v);
    v = at(v).next;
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
  const VertexId after = at(before).next;
  slot(v) = {k, after, before};
  slot(before).next = v;
  slot(after).previous = v;
  changed(k);
  return k;
}

void CurveIndex::unlink(VertexId v) {
  const Entry e = at(v);
  if (!e.onCurve()) return;
  slot(e.previous).next = e.next;
  slot(e.next).previous = e.previous;
  if (first_[e.curve] == v) first_[e.curve] = e.next;
  clear(v);
  if (sparse_) sparsePosition_.erase(v);
  changed(e.curve);
}

void CurveIndex::renumber(VertexId from, VertexId to) {
  const Entry e = at(from);
  clear(from);
  if (sparse_) sparsePosition_.erase(from);
  if (!e.onCurve()) {
    if (!sparse_) slot(to) = e;  // Dense: `to` is made to exist, as before
    return;
  }
  slot(to) = e;
  slot(e.previous).next = to;
  slot(e.next).previous = to;
  if (first_[e.curve] == from) first_[e.curve] = to;
  changed(e.curve);
}

void CurveIndex::truncate(std::size_t count) {
  if (sparse_) {
    std::erase_if(sparseEntries_, [count](const auto& e) { return e.first >= count; });
    std::erase_if(sparsePosition_, [count](const auto& e) { return e.first >= count; });
    return;
  }
  if (entries_.size() > count) entries_.resize(count);
  if (position_.size() > count) position_.resize(count);
}

}  // namespace harley
