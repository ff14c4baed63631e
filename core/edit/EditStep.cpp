#include "edit/EditStep.h"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <string>

#include "mesh/Connectivity.h"

namespace harley {

namespace {

template <class T>
std::size_t bytesOf(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

template <class T>
void release(std::vector<T>& v) {
  std::vector<T>().swap(v);
}

}  // namespace

std::size_t domainMemoryBytes(const Domain& domain) {
  std::size_t bytes = sizeof(Domain) + domain.mesh.memoryBytes() + bytesOf(domain.curves);
  for (const DomainCurve& c : domain.curves) bytes += bytesOf(c.vertices);
  return bytes;
}

std::size_t EditStep::memoryBytes() const {
  std::size_t bytes = sizeof(EditStep) + bytesOf(vertices_) + bytesOf(vertexValues_) + bytesOf(vertexTail_) +
                      bytesOf(vertexTailValues_) + bytesOf(triangles_) + bytesOf(triangleTail_) +
                      bytesOf(curveOps_) + bytesOf(added_) + bytesOf(removed_) + bytesOf(moved_) +
                      bytesOf(renumbered_) + bytesOf(otherValues_);
  for (const auto& v : otherValues_) bytes += bytesOf(v);
  if (other_) bytes += domainMemoryBytes(*other_);
  if (otherMarkers_) {
    bytes += bytesOf(*otherMarkers_);
    for (const Marker& m : *otherMarkers_) bytes += m.name.capacity();
  }
  return bytes;
}

std::size_t EditStep::stride(std::span<VertexAttribute* const> attributes) const {
  std::size_t s = 0;
  for (const VertexAttribute* a : attributes) s += a->bytesPerVertex();
  return s;
}

EditChanges EditStep::undo(Domain& domain, std::span<VertexAttribute* const> attributes) {
  if (!applied_) throw std::logic_error("undo of an edit step that is not applied");
  return toggle(domain, attributes);
}

EditChanges EditStep::redo(Domain& domain, std::span<VertexAttribute* const> attributes) {
  if (applied_) throw std::logic_error("redo of an edit step that is applied");
  return toggle(domain, attributes);
}

std::shared_ptr<EditStep> EditStep::replacement(Domain before,
                                                std::vector<std::vector<std::byte>> attributesBefore) {
  auto step = std::make_shared<EditStep>();
  step->kind_ = EditKind::ReplaceDomain;
  step->other_ = std::make_unique<Domain>(std::move(before));
  step->otherValues_ = std::move(attributesBefore);
  step->attributeCount_ = step->otherValues_.size();
  return step;
}

std::shared_ptr<EditStep> EditStep::markerChange(std::vector<Marker> before) {
  auto step = std::make_shared<EditStep>();
  step->kind_ = EditKind::SetMarkers;
  step->otherMarkers_ = std::move(before);
  return step;
}

void EditStep::applyCurves(Domain& domain, bool forward) const {
  const auto apply = [&](const CurveOp& op, bool ahead) {
    if (op.curve >= domain.curves.size()) throw std::logic_error("edit step: curve out of range");
    std::vector<VertexId>& c = domain.curves[op.curve].vertices;
    const bool insert = (op.kind == CurveOp::Kind::Insert) == ahead;
    if (op.kind == CurveOp::Kind::Rename) {
      if (op.position >= c.size()) throw std::logic_error("edit step: curve position out of range");
      c[op.position] = ahead ? op.vertex : op.previous;
    } else if (insert) {
      if (op.position > c.size()) throw std::logic_error("edit step: curve position out of range");
      c.insert(c.begin() + op.position, op.vertex);
    } else {
      if (op.position >= c.size() || c[op.position] != op.vertex)
        throw std::logic_error("edit step: the curve is not in the state the step left");
      c.erase(c.begin() + op.position);
    }
  };
  if (forward) {
    for (const CurveOp& op : curveOps_) apply(op, true);
  } else {
    for (auto it = curveOps_.rbegin(); it != curveOps_.rend(); ++it) apply(*it, false);
  }
}

EditChanges EditStep::describe(const Mesh& mesh, bool forward) const {
  EditChanges c;
  c.verticesBefore = forward ? v0_ : v1_;
  c.verticesAfter = forward ? v1_ : v0_;
  c.triangleSlotsBefore = forward ? t0_ : t1_;
  c.triangleSlotsAfter = forward ? t1_ : t0_;
  c.flips = flips_;
  if (forward) {
    c.verticesAdded = added_;
    c.verticesRemoved = removed_;
    c.verticesRenumbered = renumbered_;
  } else {
    c.verticesAdded = removed_;
    c.verticesRemoved = added_;
    for (auto it = renumbered_.rbegin(); it != renumbered_.rend(); ++it)
      c.verticesRenumbered.push_back({it->to, it->from});
  }
  c.verticesMoved = moved_;
  std::vector<TriangleId>& t = c.trianglesChanged;
  for (const TriangleImage& img : triangles_) t.push_back(img.id);
  for (std::size_t s = std::min(t0_, t1_); s < c.triangleSlotsAfter; ++s)
    t.push_back(static_cast<TriangleId>(s));
  for (VertexId v : moved_)
    if (v < mesh.vertexCount()) forEachTriangleAround(mesh, v, [&t](TriangleId x, int) { t.push_back(x); });
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return c;
}

std::uint64_t EditStep::stateHash(const Mesh& mesh) const {
  std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a over the bytes of the slots' contents
  const auto mix = [&h](const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ull;
  };
  const auto vertex = [&](VertexId v) {
    const Point2 p = mesh.point(v);
    const TriangleId hint = mesh.vertexTriangle(v);
    mix(&p, sizeof p);
    mix(&hint, sizeof hint);
  };
  const auto triangle = [&](TriangleId t) {
    const Triangle& T = mesh.triangle(t);
    const std::uint8_t f = mesh.flags(t);
    mix(T.v.data(), sizeof T.v);
    mix(T.n.data(), sizeof T.n);
    mix(&f, 1);
  };
  for (const VertexImage& img : vertices_) vertex(img.id);
  for (std::size_t v = std::min(v0_, v1_); v < mesh.vertexCount(); ++v) vertex(static_cast<VertexId>(v));
  for (const TriangleImage& img : triangles_) triangle(img.id);
  for (std::size_t t = std::min(t0_, t1_); t < mesh.triangleSlotCount(); ++t)
    triangle(static_cast<TriangleId>(t));
  const TriangleId inf = mesh.vertexTriangle(kInfiniteVertex);
  mix(&inf, sizeof inf);
  return h;
}

EditChanges EditStep::toggle(Domain& domain, std::span<VertexAttribute* const> attributes) {
  Mesh& mesh = domain.mesh;
  const bool undoing = applied_;
  if (otherMarkers_) {  // the markers alone: the mesh and the attributes stay as they are
    EditChanges c;
    c.wholeDomain = true;
    c.verticesBefore = c.verticesAfter = mesh.vertexCount();
    c.triangleSlotsBefore = c.triangleSlotsAfter = mesh.triangleSlotCount();
    std::swap(domain.markers, *otherMarkers_);
    applied_ = !applied_;
    return c;
  }
  if (attributes.size() != attributeCount_)
    throw std::logic_error("edit step: not the vertex attributes it was made with");

  if (other_) {
    EditChanges c;
    c.wholeDomain = true;
    c.verticesBefore = mesh.vertexCount();
    c.triangleSlotsBefore = mesh.triangleSlotCount();
    std::swap(domain, *other_);
    for (std::size_t k = 0; k < attributes.size(); ++k) {
      VertexAttribute& a = *attributes[k];
      const std::size_t bpv = a.bytesPerVertex();
      std::vector<std::byte> now(a.size() * bpv);
      for (std::size_t v = 0; v < a.size(); ++v) a.save(static_cast<VertexId>(v), now.data() + v * bpv);
      const std::vector<std::byte>& stored = otherValues_[k];
      a.resize(stored.size() / bpv);
      for (std::size_t v = 0; v < a.size(); ++v) a.load(static_cast<VertexId>(v), stored.data() + v * bpv);
      otherValues_[k] = std::move(now);
    }
    c.verticesAfter = mesh.vertexCount();
    c.triangleSlotsAfter = mesh.triangleSlotCount();
    applied_ = !applied_;
    return c;
  }

  const std::size_t vCur = undoing ? v1_ : v0_, vTarget = undoing ? v0_ : v1_;
  const std::size_t tCur = undoing ? t1_ : t0_, tTarget = undoing ? t0_ : t1_;
  if (mesh.vertexCount() != vCur || mesh.triangleSlotCount() != tCur)
    throw std::logic_error("edit step: the mesh is not in the state the step left (" +
                           std::to_string(mesh.vertexCount()) + " vertices, " +
                           std::to_string(mesh.triangleSlotCount()) + " triangle slots; expected " +
                           std::to_string(vCur) + " and " + std::to_string(tCur) + ")");
  if (stride(attributes) != attributeStride_)
    throw std::logic_error("edit step: not the vertex attributes it was made with");
  if (stateHash(mesh) != fingerprint_)
    throw std::logic_error(
        "edit step: the mesh is not in the state the step left (undo and redo in stack order)");
  for (const VertexAttribute* a : attributes)
    if (a->size() != vCur) throw std::logic_error("edit step: a vertex attribute's size is not the mesh's");

  applyCurves(domain, !undoing);

  // Vertices: swap the saved images with the current contents, then grow or shrink.
  std::vector<std::byte> scratch(attributeStride_);
  const auto swapValues = [&](VertexId id, std::byte* stored) {
    std::size_t offset = 0;
    for (VertexAttribute* a : attributes) {
      const std::size_t bpv = a->bytesPerVertex();
      a->save(id, scratch.data() + offset);
      a->load(id, stored + offset);
      std::memcpy(stored + offset, scratch.data() + offset, bpv);
      offset += bpv;
    }
  };
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    VertexImage& img = vertices_[i];
    const Point2 p = mesh.point(img.id);
    const TriangleId h = mesh.vertexTriangle(img.id);
    mesh.setPoint(img.id, img.point);
    mesh.setVertexTriangle(img.id, img.hint);
    img.point = p;
    img.hint = h;
    swapValues(img.id, vertexValues_.data() + i * attributeStride_);
  }
  if (vTarget > vCur) {
    for (const VertexImage& img : vertexTail_) {
      const VertexId id = mesh.addVertex(img.point);
      mesh.setVertexTriangle(id, img.hint);
    }
    for (VertexAttribute* a : attributes) a->resize(vTarget);
    for (std::size_t i = 0; i < vertexTail_.size(); ++i) {
      std::size_t offset = 0;
      for (VertexAttribute* a : attributes) {
        a->load(vertexTail_[i].id, vertexTailValues_.data() + i * attributeStride_ + offset);
        offset += a->bytesPerVertex();
      }
    }
    release(vertexTail_);
    release(vertexTailValues_);
  } else if (vTarget < vCur) {
    vertexTail_.resize(vCur - vTarget);
    vertexTailValues_.resize((vCur - vTarget) * attributeStride_);
    for (std::size_t i = 0; i < vertexTail_.size(); ++i) {
      const auto id = static_cast<VertexId>(vTarget + i);
      vertexTail_[i] = {mesh.point(id), id, mesh.vertexTriangle(id)};
      std::size_t offset = 0;
      for (VertexAttribute* a : attributes) {
        a->save(id, vertexTailValues_.data() + i * attributeStride_ + offset);
        offset += a->bytesPerVertex();
      }
    }
    mesh.truncateVertices(vTarget);
    for (VertexAttribute* a : attributes) a->resize(vTarget);
  }

  // Triangles likewise.
  for (TriangleImage& img : triangles_) {
    const Triangle now = mesh.triangle(img.id);
    const std::uint8_t flags = mesh.flags(img.id);
    mesh.triangle(img.id) = img.triangle;
    mesh.setFlags(img.id, img.flags);
    img.triangle = now;
    img.flags = flags;
  }
  if (tTarget > tCur) {
    for (const TriangleImage& img : triangleTail_) mesh.appendTriangle(img.triangle, img.flags);
    release(triangleTail_);
  } else if (tTarget < tCur) {
    triangleTail_.resize(tCur - tTarget);
    for (std::size_t i = 0; i < triangleTail_.size(); ++i) {
      const auto id = static_cast<TriangleId>(tTarget + i);
      triangleTail_[i] = {mesh.triangle(id), id, mesh.flags(id)};
    }
    mesh.truncateTriangles(tTarget);
  }

  const TriangleId infinite = mesh.vertexTriangle(kInfiniteVertex);
  mesh.setVertexTriangle(kInfiniteVertex, infinite_);
  infinite_ = infinite;

  applied_ = !applied_;
  fingerprint_ = stateHash(mesh);
  return describe(mesh, !undoing);
}

// ---- EditRecorder ----

EditRecorder::EditRecorder(Domain& domain, const std::vector<VertexAttribute*>& attributes)
    : domain_(domain), attributes_(attributes) {}

void EditRecorder::begin(EditKind kind) {
  const Mesh& mesh = domain_.mesh;
  for (const VertexAttribute* a : attributes_)
    if (a->size() != mesh.vertexCount())
      throw std::invalid_argument("a vertex attribute holds " + std::to_string(a->size()) +
                                  " values for a mesh of " + std::to_string(mesh.vertexCount()) +
                                  " vertices");
  step_ = std::make_shared<EditStep>();
  step_->kind_ = kind;
  step_->v0_ = mesh.vertexCount();
  step_->t0_ = mesh.triangleSlotCount();
  step_->infinite_ = mesh.vertexTriangle(kInfiniteVertex);
  step_->attributeCount_ = attributes_.size();
  step_->attributeStride_ = step_->stride(attributes_);
  savedVertices_.clear();
  savedTriangles_.clear();
  moved_.clear();
  splits_.clear();
}

void EditRecorder::saveVertex(VertexId v) {
  if (!step_ || v == kInfiniteVertex || v >= step_->v0_) return;
  if (!savedVertices_.insert(v).second) return;
  const Mesh& mesh = domain_.mesh;
  step_->vertices_.push_back({mesh.point(v), v, mesh.vertexTriangle(v)});
  std::vector<std::byte>& values = step_->vertexValues_;
  std::size_t offset = values.size();
  values.resize(offset + step_->attributeStride_);
  for (const VertexAttribute* a : attributes_) {
    a->save(v, values.data() + offset);
    offset += a->bytesPerVertex();
  }
}

void EditRecorder::saveTriangle(TriangleId t) {
  if (!step_ || t == kNoId || t >= step_->t0_) return;
  if (!savedTriangles_.insert(t).second) return;
  const Mesh& mesh = domain_.mesh;
  step_->triangles_.push_back({mesh.triangle(t), t, mesh.flags(t)});
}

void EditRecorder::saveTriangleAndNeighbours(TriangleId t) {
  if (t == kNoId) return;
  saveTriangle(t);
  const Triangle T = domain_.mesh.triangle(t);
  for (int k = 0; k < 3; ++k) {
    saveTriangle(T.n[k]);
    saveVertex(T.v[k]);
  }
}

void EditRecorder::movePoint(VertexId v, const Point2& p) {
  saveVertex(v);
  domain_.mesh.setPoint(v, p);
  if (moved_.insert(v).second) step_->moved_.push_back(v);
}

void EditRecorder::curveInsert(std::uint32_t curve, std::uint32_t position, VertexId v) {
  std::vector<VertexId>& c = domain_.curves[curve].vertices;
  c.insert(c.begin() + position, v);
  curveInserted(curve, position, v);
}

void EditRecorder::curveInserted(std::uint32_t curve, std::uint32_t position, VertexId v) {
  step_->curveOps_.push_back({EditStep::CurveOp::Kind::Insert, curve, position, v, kNoId});
}

void EditRecorder::curveErase(std::uint32_t curve, std::uint32_t position) {
  std::vector<VertexId>& c = domain_.curves[curve].vertices;
  step_->curveOps_.push_back({EditStep::CurveOp::Kind::Erase, curve, position, c[position], kNoId});
  c.erase(c.begin() + position);
}

void EditRecorder::curveRename(std::uint32_t curve, std::uint32_t position, VertexId to) {
  std::vector<VertexId>& c = domain_.curves[curve].vertices;
  step_->curveOps_.push_back({EditStep::CurveOp::Kind::Rename, curve, position, to, c[position]});
  c[position] = to;
}

void EditRecorder::growAttributes(VertexId v) {
  for (VertexAttribute* a : attributes_)
    if (a->size() <= v) a->resize(std::size_t(v) + 1);
}

void EditRecorder::onInsertInTriangle(VertexId v, TriangleId t, const std::array<VertexId, 3>& corners) {
  if (!step_) return;
  saveTriangleAndNeighbours(t);
  step_->added_.push_back(v);
  growAttributes(v);
  if (attributes_.empty()) return;
  const Mesh& mesh = domain_.mesh;
  const Point2 p = mesh.point(v);
  const int inf = corners[0] == kInfiniteVertex   ? 0
                  : corners[1] == kInfiniteVertex ? 1
                  : corners[2] == kInfiniteVertex ? 2
                                                  : -1;
  if (inf >= 0) {
    // Beyond a hull edge: the value at the nearest point of the edge.
    const VertexId a = corners[next3(inf)], b = corners[prev3(inf)];
    const Point2 pa = mesh.point(a), pb = mesh.point(b);
    const double dx = pb.x - pa.x, dy = pb.y - pa.y;
    const double s = std::clamp(((p.x - pa.x) * dx + (p.y - pa.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    const VertexId from[2] = {a, b};
    const double w[2] = {1.0 - s, s};
    for (VertexAttribute* x : attributes_) x->interpolate(v, from, w);
    return;
  }
  const Point2 a = mesh.point(corners[0]), b = mesh.point(corners[1]), c = mesh.point(corners[2]);
  const auto cross = [](const Point2& o, const Point2& q, const Point2& r) {
    return (q.x - o.x) * (r.y - o.y) - (q.y - o.y) * (r.x - o.x);
  };
  const double area = cross(a, b, c);
  double w[3] = {cross(p, b, c) / area, cross(a, p, c) / area, 0.0};
  w[2] = 1.0 - w[0] - w[1];
  for (VertexAttribute* x : attributes_) x->interpolate(v, corners, w);
}

void EditRecorder::onInsertOnEdge(VertexId v, TriangleId t, int i, VertexId a, VertexId b, bool constrained) {
  if (!step_) return;
  const TriangleId u = domain_.mesh.triangle(t).n[i];
  saveTriangleAndNeighbours(t);
  saveTriangleAndNeighbours(u);
  step_->added_.push_back(v);
  if (constrained) splits_.push_back({v, a, b});
  growAttributes(v);
  if (attributes_.empty()) return;
  const Mesh& mesh = domain_.mesh;
  const Point2 p = mesh.point(v), pa = mesh.point(a), pb = mesh.point(b);
  const double dx = pb.x - pa.x, dy = pb.y - pa.y;
  const double s = std::clamp(((p.x - pa.x) * dx + (p.y - pa.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  const VertexId from[2] = {a, b};
  const double w[2] = {1.0 - s, s};
  for (VertexAttribute* x : attributes_) x->interpolate(v, from, w);
}

void EditRecorder::onBeforeFlip(TriangleId t, int i) {
  if (!step_) return;
  saveTriangleAndNeighbours(t);
  saveTriangleAndNeighbours(domain_.mesh.triangle(t).n[i]);
}

std::shared_ptr<EditStep> EditRecorder::finish(EditChanges* changes) {
  std::shared_ptr<EditStep> step = std::move(step_);
  step_.reset();
  const Mesh& mesh = domain_.mesh;
  step->v1_ = mesh.vertexCount();
  step->t1_ = mesh.triangleSlotCount();
  const std::size_t stride = step->attributeStride_;

  // Images of slots that exist in both states stay; those of slots the edit removed form the tail.
  {
    const std::size_t keep = std::min(step->v0_, step->v1_);
    std::vector<EditStep::VertexImage> prefix;
    std::vector<std::byte> prefixValues;
    std::vector<std::size_t> tail;
    for (std::size_t i = 0; i < step->vertices_.size(); ++i) {
      if (step->vertices_[i].id < keep) {
        prefix.push_back(step->vertices_[i]);
        prefixValues.insert(prefixValues.end(), step->vertexValues_.begin() + i * stride,
                            step->vertexValues_.begin() + (i + 1) * stride);
      } else {
        tail.push_back(i);
      }
    }
    if (tail.size() != step->v0_ - keep)
      throw std::logic_error("edit recorder: a removed vertex was not saved before it was removed");
    std::sort(tail.begin(), tail.end(),
              [&](std::size_t p, std::size_t q) { return step->vertices_[p].id < step->vertices_[q].id; });
    for (std::size_t i : tail) {
      step->vertexTail_.push_back(step->vertices_[i]);
      step->vertexTailValues_.insert(step->vertexTailValues_.end(), step->vertexValues_.begin() + i * stride,
                                     step->vertexValues_.begin() + (i + 1) * stride);
    }
    step->vertices_ = std::move(prefix);
    step->vertexValues_ = std::move(prefixValues);
  }
  {
    const std::size_t keep = std::min(step->t0_, step->t1_);
    std::vector<EditStep::TriangleImage> prefix;
    for (const EditStep::TriangleImage& img : step->triangles_) {
      if (img.id < keep)
        prefix.push_back(img);
      else
        step->triangleTail_.push_back(img);
    }
    if (step->triangleTail_.size() != step->t0_ - keep)
      throw std::logic_error("edit recorder: a removed triangle slot was not saved before it was removed");
    std::sort(step->triangleTail_.begin(), step->triangleTail_.end(),
              [](const auto& p, const auto& q) { return p.id < q.id; });
    step->triangles_ = std::move(prefix);
  }
  step->vertices_.shrink_to_fit();
  step->vertexValues_.shrink_to_fit();
  step->vertexTail_.shrink_to_fit();
  step->vertexTailValues_.shrink_to_fit();
  step->triangles_.shrink_to_fit();
  step->triangleTail_.shrink_to_fit();
  step->curveOps_.shrink_to_fit();
  step->added_.shrink_to_fit();
  step->removed_.shrink_to_fit();
  step->moved_.shrink_to_fit();
  step->renumbered_.shrink_to_fit();
  step->fingerprint_ = step->stateHash(mesh);
  if (changes) *changes = step->describe(mesh, true);
  savedVertices_.clear();
  savedTriangles_.clear();
  moved_.clear();
  return step;
}

void EditRecorder::rollback() {
  std::shared_ptr<EditStep> step = finish();
  step->undo(domain_, attributes_);
}

}  // namespace harley
