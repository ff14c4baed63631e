#include "partition/CommunicationGraph.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

#include "io/AtomicFile.h"

namespace harley {

CommunicationGraph communicationGraph(std::span<const std::array<VertexId, 3>> corners,
                                      std::size_t vertexCount, std::span<const std::uint32_t> part,
                                      std::uint32_t partCount) {
  if (part.size() != corners.size())
    throw std::invalid_argument("communicationGraph: one part per cell is needed");
  // The parts round every vertex (compressed rows: three entries per cell corner).
  std::vector<std::uint32_t> start(vertexCount + 1, 0);
  for (const auto& k : corners)
    for (const VertexId v : k) {
      if (v >= vertexCount)
        throw std::invalid_argument("communicationGraph: a corner is beyond the vertices");
      ++start[v + 1];
    }
  for (std::size_t v = 0; v < vertexCount; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> partsAt(start.back());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t c = 0; c < corners.size(); ++c) {
      if (part[c] >= partCount) throw std::invalid_argument("communicationGraph: a part is beyond partCount");
      for (const VertexId v : corners[c]) partsAt[fill[v]++] = part[c];
    }
  }
  // Every pair of distinct parts at a vertex shares it.
  std::vector<std::uint64_t> pairs;
  std::vector<std::uint32_t> here;
  for (std::size_t v = 0; v < vertexCount; ++v) {
    here.assign(partsAt.begin() + start[v], partsAt.begin() + start[v + 1]);
    std::sort(here.begin(), here.end());
    here.erase(std::unique(here.begin(), here.end()), here.end());
    for (std::size_t i = 0; i < here.size(); ++i)
      for (std::size_t j = i + 1; j < here.size(); ++j)
        pairs.push_back(std::uint64_t(here[i]) * partCount + here[j]);
  }
  std::sort(pairs.begin(), pairs.end());
  CommunicationGraph g;
  g.partCount = partCount;
  g.degree.assign(partCount, 0);
  for (std::size_t i = 0; i < pairs.size();) {
    std::size_t j = i;
    while (j < pairs.size() && pairs[j] == pairs[i]) ++j;
    Exchange e;
    e.a = static_cast<std::uint32_t>(pairs[i] / partCount);
    e.b = static_cast<std::uint32_t>(pairs[i] % partCount);
    e.sharedVertices = static_cast<std::uint32_t>(j - i);
    g.exchanges.push_back(e);
    ++g.degree[e.a];
    ++g.degree[e.b];
    i = j;
  }
  for (const std::uint32_t d : g.degree) g.maxDegree = std::max(g.maxDegree, d);
  colourExchanges(g);
  return g;
}

namespace {

// Misra and Gries' edge colouring of a communication graph's exchanges, with the state its steps share: the
// colour of each exchange, and for each part and colour the part's exchange of that colour.
class EdgeColouring {
 public:
  explicit EdgeColouring(const CommunicationGraph& g)
      : g_(g),
        n_(g.partCount),
        colours_(g.maxDegree + 1),
        at_(std::size_t(n_) * colours_, kNoId),
        colour_(g.exchanges.size(), kNoId) {
    for (std::uint32_t e = 0; e < g_.exchanges.size(); ++e)
      edgeOf_[std::uint64_t(g_.exchanges[e].a) * n_ + g_.exchanges[e].b] = e;
  }

  std::uint32_t colourOf(std::uint32_t e) const { return colour_[e]; }

  // Colours exchange e0 (a Misra-Gries step: a maximal fan, a cd-path inverted, the fan rotated).
  void colourByFan(std::uint32_t e0) {
    const std::uint32_t u = g_.exchanges[e0].a, v = g_.exchanges[e0].b;
    growFan(u, v);
    const std::uint32_t c = freeColour(u), d = freeColour(fan_.back());
    // Invert the cd-path from u (it starts with u's d-edge, if any; c is free on u).
    if (c != d) {
      alternatingPath(u, d, c, kNoId);
      swapColours(c, d);
    }
    rotateFan(u, d);
  }

  // Misra-Gries may use maxDegree + 1 colours where maxDegree would do (an even cycle, any bipartite graph):
  // tries to empty the last colour, moving each of its exchanges to a colour free at both ends, or free at
  // one end after swapping an alternating chain of two colours from the other (as the fan step does). Every
  // move keeps the colouring proper, so the bound holds whatever happens. Returns whether it emptied it.
  bool emptyLastColour(std::uint32_t last) {
    for (std::uint32_t e = 0; e < colour_.size(); ++e) {
      if (colour_[e] != last) continue;
      const std::uint32_t u = g_.exchanges[e].a, v = g_.exchanges[e].b;
      bool moved = false;
      for (std::uint32_t c = 0; c < last && !moved; ++c)
        if (isFree(u, c) && isFree(v, c)) setColour(e, c), moved = true;
      for (std::uint32_t a = 0; a < last && !moved; ++a) {
        if (!isFree(u, a)) continue;
        for (std::uint32_t b = 0; b < last && !moved; ++b) {
          if (b == a || !isFree(v, b)) continue;
          // The a/b chain from v (it starts with v's a-edge); if it does not reach u, swapping it frees a at
          // v.
          if (alternatingPath(v, a, b, u)) continue;
          swapColours(a, b);
          setColour(e, a);
          moved = true;
        }
      }
      if (!moved) return false;
    }
    return true;
  }

 private:
  std::uint32_t other(std::uint32_t e, std::uint32_t x) const {
    return g_.exchanges[e].a == x ? g_.exchanges[e].b : g_.exchanges[e].a;
  }
  std::uint32_t edge(std::uint32_t x, std::uint32_t y) const {
    return edgeOf_.at(x < y ? std::uint64_t(x) * n_ + y : std::uint64_t(y) * n_ + x);
  }
  bool isFree(std::uint32_t x, std::uint32_t c) const { return at_[std::size_t(x) * colours_ + c] == kNoId; }
  std::uint32_t freeColour(std::uint32_t x) const {
    for (std::uint32_t c = 0; c < colours_; ++c)
      if (isFree(x, c)) return c;
    return kNoId;  // impossible: x has at most maxDegree exchanges, one of them uncoloured
  }
  void setColour(std::uint32_t e, std::uint32_t c) {
    if (colour_[e] != kNoId) {
      at_[std::size_t(g_.exchanges[e].a) * colours_ + colour_[e]] = kNoId;
      at_[std::size_t(g_.exchanges[e].b) * colours_ + colour_[e]] = kNoId;
    }
    colour_[e] = c;
    if (c != kNoId) {
      at_[std::size_t(g_.exchanges[e].a) * colours_ + c] = e;
      at_[std::size_t(g_.exchanges[e].b) * colours_ + c] = e;
    }
  }

  // A maximal fan of u from v into fan_: each next neighbour's edge from u has a colour free on the previous
  // one.
  void growFan(std::uint32_t u, std::uint32_t v) {
    fan_.assign(1, v);
    for (bool grown = true; grown;) {
      grown = false;
      const std::uint32_t last = fan_.back();
      for (std::uint32_t c = 0; c < colours_ && !grown; ++c) {
        if (!isFree(last, c)) continue;
        const std::uint32_t e = at_[std::size_t(u) * colours_ + c];
        if (e == kNoId) continue;
        const std::uint32_t z = other(e, u);
        if (std::find(fan_.begin(), fan_.end(), z) != fan_.end()) continue;
        fan_.push_back(z);
        grown = true;
      }
    }
  }

  // The first fan vertex w on which d is free such that the fan up to w is still a fan; rotates the fan's
  // colours down to it and gives its edge d.
  void rotateFan(std::uint32_t u, std::uint32_t d) {
    std::size_t w = fan_.size() - 1;
    for (std::size_t i = 0; i < fan_.size(); ++i) {
      bool isFan = true;
      for (std::size_t j = 0; j + 1 <= i && isFan; ++j) {
        const std::uint32_t cj = colour_[edge(u, fan_[j + 1])];
        isFan = cj != kNoId && isFree(fan_[j], cj);
      }
      if (!isFan) break;
      if (isFree(fan_[i], d)) {
        w = i;
        break;
      }
    }
    std::vector<std::uint32_t> shifted(w);
    for (std::size_t i = 0; i < w; ++i) shifted[i] = colour_[edge(u, fan_[i + 1])];
    for (std::size_t i = 0; i < w; ++i) setColour(edge(u, fan_[i + 1]), kNoId);
    for (std::size_t i = 0; i < w; ++i) setColour(edge(u, fan_[i]), shifted[i]);
    setColour(edge(u, fan_[w]), d);
  }

  // The chain from x of exchanges coloured first, second, first, ... into path_; whether it passes through
  // part `target`.
  bool alternatingPath(std::uint32_t x, std::uint32_t first, std::uint32_t second, std::uint32_t target) {
    path_.clear();
    bool reaches = false;
    for (std::uint32_t col = first;;) {
      const std::uint32_t e = at_[std::size_t(x) * colours_ + col];
      if (e == kNoId) break;
      path_.push_back(e);
      x = other(e, x);
      if (x == target) reaches = true;
      col = col == first ? second : first;
    }
    return reaches;
  }

  // Swaps colours a and b along path_.
  void swapColours(std::uint32_t a, std::uint32_t b) {
    std::vector<std::uint32_t> was(path_.size());
    for (std::size_t i = 0; i < path_.size(); ++i) {
      was[i] = colour_[path_[i]];
      setColour(path_[i], kNoId);
    }
    for (std::size_t i = 0; i < path_.size(); ++i) setColour(path_[i], was[i] == a ? b : a);
  }

  const CommunicationGraph& g_;
  const std::uint32_t n_, colours_;
  std::vector<std::uint32_t> at_;      ///< at_[x * colours_ + c]: the exchange of part x coloured c, or none
  std::vector<std::uint32_t> colour_;  ///< per exchange, or kNoId
  std::unordered_map<std::uint64_t, std::uint32_t> edgeOf_;
  std::vector<std::uint32_t> fan_, path_;
};

}  // namespace

void colourExchanges(CommunicationGraph& g) {
  const std::uint32_t m = static_cast<std::uint32_t>(g.exchanges.size());
  EdgeColouring colouring(g);
  for (std::uint32_t e = 0; e < m; ++e) colouring.colourByFan(e);
  std::uint32_t used = 0;
  for (std::uint32_t e = 0; e < m; ++e) used = std::max(used, colouring.colourOf(e) + 1);
  while (used > 1 && used >= g.maxDegree + 1 && colouring.emptyLastColour(used - 1)) --used;

  g.cycleCount = 0;
  for (std::uint32_t e = 0; e < m; ++e) {
    g.exchanges[e].cycle = colouring.colourOf(e);
    g.cycleCount = std::max(g.cycleCount, g.exchanges[e].cycle + 1);
  }
  std::sort(g.exchanges.begin(), g.exchanges.end(), [](const Exchange& p, const Exchange& q) {
    return p.cycle != q.cycle ? p.cycle < q.cycle : p.a != q.a ? p.a < q.a : p.b < q.b;
  });
}

std::string checkSchedule(const CommunicationGraph& g) {
  std::vector<std::vector<std::uint32_t>> cycles(g.partCount);
  for (const Exchange& e : g.exchanges) {
    if (e.a >= g.partCount || e.b >= g.partCount || e.a == e.b)
      return "exchange " + std::to_string(e.a) + "-" + std::to_string(e.b) + " names no pair of parts";
    if (e.cycle >= g.cycleCount)
      return "exchange " + std::to_string(e.a) + "-" + std::to_string(e.b) + " has no cycle";
    cycles[e.a].push_back(e.cycle);
    cycles[e.b].push_back(e.cycle);
  }
  for (std::uint32_t p = 0; p < g.partCount; ++p) {
    std::sort(cycles[p].begin(), cycles[p].end());
    if (std::adjacent_find(cycles[p].begin(), cycles[p].end()) != cycles[p].end())
      return "part " + std::to_string(p) + " has two exchanges in one cycle";
  }
  if (g.cycleCount > g.maxDegree + 1)
    return std::to_string(g.cycleCount) +
           " cycles, more than max degree + 1 = " + std::to_string(g.maxDegree + 1);
  return "";
}

CommunicationCost communicationCost(const CommunicationGraph& g, double alpha, double beta) {
  CommunicationCost cost;
  std::vector<std::uint32_t> longest(g.cycleCount, 0);
  for (const Exchange& e : g.exchanges) longest[e.cycle] = std::max(longest[e.cycle], e.sharedVertices);
  for (const std::uint32_t m : longest) {
    cost.perCycle.push_back(alpha + beta * m);
    cost.total += cost.perCycle.back();
  }
  return cost;
}

std::string partFileName(const std::string& base, std::uint32_t parts) {
  return base + ".part." + std::to_string(parts);
}
std::string scheduleFileName(const std::string& base, std::uint32_t parts) {
  return base + ".comm." + std::to_string(parts);
}

void writePartFile(const std::string& path, std::span<const std::uint32_t> part) {
  AtomicFileWriter out(path);
  for (const std::uint32_t p : part) {
    out.writeInt(p);
    out.write('\n');
  }
  out.commit();
}

void writeScheduleFile(const std::string& path, const CommunicationGraph& g) {
  AtomicFileWriter out(path);
  for (const Exchange& e : g.exchanges) {
    out.writeInt(e.cycle + 1);
    out.write(' ');
    out.writeInt(e.a);
    out.write(' ');
    out.writeInt(e.b);
    out.write(' ');
    out.writeInt(e.sharedVertices);
    out.write('\n');
  }
  out.commit();
}

}  // namespace harley
