// Cuthill-McKee ordering of a (sub-)graph from a pseudo-peripheral vertex (manual 2.2.2).
#include <algorithm>

#include "partition/Bisection.h"

namespace harley {

namespace {

// Breadth-first levels from `root`; returns the eccentricity and fills `last` with the last level.
std::uint32_t levels(const DualGraph& g, std::uint32_t root, std::vector<std::uint32_t>& depth,
                     std::vector<std::uint32_t>& queue, std::vector<std::uint32_t>& last) {
  queue.clear();
  queue.push_back(root);
  depth[root] = 0;
  std::uint32_t ecc = 0;
  for (std::size_t h = 0; h < queue.size(); ++h) {
    const std::uint32_t v = queue[h];
    ecc = depth[v];
    for (const std::uint32_t u : g.neighbours(v))
      if (depth[u] == kNoId) {
        depth[u] = depth[v] + 1;
        queue.push_back(u);
      }
  }
  last.clear();
  for (auto it = queue.rbegin(); it != queue.rend() && depth[*it] == ecc; ++it) last.push_back(*it);
  for (const std::uint32_t v : queue) depth[v] = kNoId;  // leave the scratch clean
  return ecc;
}

// George and Liu's search with the caller's scratch (depth all kNoId on entry and on return).
std::uint32_t peripheral(const DualGraph& g, std::uint32_t start, std::vector<std::uint32_t>& depth,
                         std::vector<std::uint32_t>& queue) {
  std::vector<std::uint32_t> last;
  std::uint32_t root = start;
  std::uint32_t ecc = levels(g, root, depth, queue, last);
  for (;;) {
    // A least-degree vertex of the last level (lowest id on a tie).
    std::uint32_t best = kNoId;
    for (const std::uint32_t v : last)
      if (best == kNoId || g.degree(v) < g.degree(best) || (g.degree(v) == g.degree(best) && v < best))
        best = v;
    if (best == kNoId || best == root) return root;
    std::vector<std::uint32_t> lastBest;
    const std::uint32_t e = levels(g, best, depth, queue, lastBest);
    if (e <= ecc) return root;
    root = best;
    ecc = e;
    last = std::move(lastBest);
  }
}

}  // namespace

std::uint32_t pseudoPeripheralVertex(const DualGraph& g, std::uint32_t start) {
  std::vector<std::uint32_t> depth(g.vertexCount(), kNoId), queue;
  return peripheral(g, start, depth, queue);
}

std::vector<std::uint32_t> cuthillMcKeeOrder(const DualGraph& g, std::vector<std::uint32_t>* level) {
  const std::uint32_t n = g.vertexCount();
  std::vector<std::uint32_t> order;
  order.reserve(n);
  std::vector<std::uint32_t> depth(n, kNoId), scratch(n, kNoId), queue;
  std::vector<std::uint32_t> next;
  std::uint32_t levelBase = 0;
  for (std::uint32_t s = 0; s < n; ++s) {
    if (depth[s] != kNoId) continue;
    const std::uint32_t root = peripheral(g, s, scratch, queue);
    const std::size_t first = order.size();
    order.push_back(root);
    depth[root] = levelBase;
    std::uint32_t deepest = levelBase;
    for (std::size_t h = first; h < order.size(); ++h) {
      const std::uint32_t v = order[h];
      next.clear();
      for (const std::uint32_t u : g.neighbours(v))
        if (depth[u] == kNoId) {
          depth[u] = depth[v] + 1;
          next.push_back(u);
        }
      std::sort(next.begin(), next.end(), [&](std::uint32_t a, std::uint32_t b) {
        return g.degree(a) < g.degree(b) || (g.degree(a) == g.degree(b) && a < b);
      });
      for (const std::uint32_t u : next) order.push_back(u);
      deepest = std::max(deepest, depth[v]);
    }
    levelBase = deepest + 1;
  }
  if (level) *level = std::move(depth);
  return order;
}

}  // namespace harley
