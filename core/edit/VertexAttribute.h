#pragma once
/// \file VertexAttribute.h
/// Per-vertex data that follows the edits of a mesh (core/edit): a flow solution, a partition label, a
/// colour. The editor keeps each attached array as long as the mesh's vertex array: it gives every new
/// vertex a value (interpolated from the cell or edge it falls in), re-interpolates a moved vertex from the
/// cell of its old star that holds its new position, moves the last vertex's value into a removed vertex's
/// slot (vertex removal compacts: docs/dev/architecture.md, "Editing"), and its undo journal saves and
/// restores the bytes of every value it changes, so undo and redo give back exactly the values there were.

#include <concepts>
#include <cstddef>
#include <cstring>
#include <functional>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "mesh/Mesh.h"

namespace harley {

class VertexAttribute {
 public:
  virtual ~VertexAttribute() = default;
  /// The size of one vertex's value as the journal stores it.
  virtual std::size_t bytesPerVertex() const = 0;
  /// Number of values held (the editor keeps it equal to the mesh's vertex count).
  virtual std::size_t size() const = 0;
  /// Grows (new values unspecified until set) or truncates the array.
  virtual void resize(std::size_t vertices) = 0;
  /// Copies v's value out as bytesPerVertex() bytes.
  virtual void save(VertexId v, std::byte* out) const = 0;
  /// Sets v's value from bytes save() wrote.
  virtual void load(VertexId v, const std::byte* in) = 0;
  /// Sets v's value to the combination of the values of `from` with `weights` (summing to 1), all read
  /// before v is written (`from` may contain v itself: a moved vertex).
  virtual void interpolate(VertexId v, std::span<const VertexId> from, std::span<const double> weights) = 0;
  /// Sets `to`'s value to `from`'s (compaction: the last vertex takes a removed vertex's id).
  virtual void copy(VertexId from, VertexId to) = 0;
};

/// A std::vector<T> of per-vertex values (T trivially copyable) as a VertexAttribute. `combine` makes a
/// value from the values and weights of an interpolation; the default is the linear combination, for
/// types with T * double and T + T (double, float, Eigen vectors, ...). A flow solution's Conserved, or a
/// partition label (take the label of the largest weight), pass their own.
template <class T>
class VectorAttribute final : public VertexAttribute {
  static_assert(std::is_trivially_copyable_v<T>, "the journal copies values as bytes");

 public:
  using Combine = std::function<T(std::span<const T> values, std::span<const double> weights)>;

  explicit VectorAttribute(std::vector<T>& values, Combine combine = {})
      : values_(values), combine_(std::move(combine)) {}

  std::size_t bytesPerVertex() const override { return sizeof(T); }
  std::size_t size() const override { return values_.size(); }
  void resize(std::size_t vertices) override { values_.resize(vertices); }
  void save(VertexId v, std::byte* out) const override { std::memcpy(out, &values_[v], sizeof(T)); }
  void load(VertexId v, const std::byte* in) override { std::memcpy(&values_[v], in, sizeof(T)); }
  void copy(VertexId from, VertexId to) override { values_[to] = values_[from]; }
  void interpolate(VertexId v, std::span<const VertexId> from, std::span<const double> weights) override {
    scratch_.clear();
    for (VertexId x : from) scratch_.push_back(values_[x]);
    const std::span<const T> in(scratch_.data(), scratch_.size());
    if (combine_) {
      values_[v] = combine_(in, weights);
    } else if constexpr (requires(const T& a, double w) {
                           { a* w } -> std::convertible_to<T>;
                           { a + a } -> std::convertible_to<T>;
                         }) {
      T sum = in[0] * weights[0];
      for (std::size_t k = 1; k < in.size(); ++k) sum = sum + in[k] * weights[k];
      values_[v] = sum;
    } else {
      throw std::logic_error("VectorAttribute: this value type needs a combine function");
    }
  }

 private:
  std::vector<T>& values_;
  Combine combine_;
  std::vector<T> scratch_;
};

}  // namespace harley
