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

void colourExchanges(CommunicationGraph& g) {
  const std::uint32_t n = g.partCount;
  const std::uint32_t colours = g.maxDegree + 1;
  const std::size_t m = g.exchanges.size();
  // at[x * colours + c]: the exchange of part x coloured c, or none.
  std::vector<std::uint32_t> at(std::size_t(n) * colours, kNoId);
  std::vector<std::uint32_t> colour(m, kNoId);
  std::unordered_map<std::uint64_t, std::uint32_t> edgeOf;
  std::vector<std::vector<std::uint32_t>> incident(n);
  for (std::uint32_t e = 0; e < m; ++e) {
    edgeOf[std::uint64_t(g.exchanges[e].a) * n + g.exchanges[e].b] = e;
    incident[g.exchanges[e].a].push_back(e);
    incident[g.exchanges[e].b].push_back(e);
  }
  const auto other = [&](std::uint32_t e, std::uint32_t x) {
    return g.exchanges[e].a == x ? g.exchanges[e].b : g.exchanges[e].a;
  };
  const auto edge = [&](std::uint32_t x, std::uint32_t y) {
    return edgeOf.at(x < y ? std::uint64_t(x) * n + y : std::uint64_t(y) * n + x);
  };
  const auto isFree = [&](std::uint32_t x, std::uint32_t c) {
    return at[std::size_t(x) * colours + c] == kNoId;
  };
  const auto freeColour = [&](std::uint32_t x) {
    for (std::uint32_t c = 0; c < colours; ++c)
      if (isFree(x, c)) return c;
    return kNoId;  // impossible: x has at most maxDegree exchanges, one of them uncoloured
  };
  const auto setColour = [&](std::uint32_t e, std::uint32_t c) {
    if (colour[e] != kNoId) {
      at[std::size_t(g.exchanges[e].a) * colours + colour[e]] = kNoId;
      at[std::size_t(g.exchanges[e].b) * colours + colour[e]] = kNoId;
    }
    colour[e] = c;
    if (c != kNoId) {
      at[std::size_t(g.exchanges[e].a) * colours + c] = e;
      at[std::size_t(g.exchanges[e].b) * colours + c] = e;
    }
  };

  std::vector<std::uint32_t> fan, path;
  for (std::uint32_t e0 = 0; e0 < m; ++e0) {
    const std::uint32_t u = g.exchanges[e0].a, v = g.exchanges[e0].b;
    // A maximal fan of u from v: each next neighbour's edge from u has a colour free on the previous one.
    fan.assign(1, v);
    for (bool grown = true; grown;) {
      grown = false;
      const std::uint32_t last = fan.back();
      for (std::uint32_t c = 0; c < colours && !grown; ++c) {
        if (!isFree(last, c)) continue;
        const std::uint32_t e = at[std::size_t(u) * colours + c];
        if (e == kNoId) continue;
        const std::uint32_t z = other(e, u);
        if (std::find(fan.begin(), fan.end(), z) != fan.end()) continue;
        fan.push_back(z);
        grown = true;
      }
    }
    const std::uint32_t c = freeColour(u), d = freeColour(fan.back());
    // Invert the cd-path from u (it starts with u's d-edge, if any; c is free on u).
    if (c != d) {
      path.clear();
      std::uint32_t x = u, col = d;
      for (;;) {
        const std::uint32_t e = at[std::size_t(x) * colours + col];
        if (e == kNoId) break;
        path.push_back(e);
        x = other(e, x);
        col = col == d ? c : d;
      }
      std::vector<std::uint32_t> was(path.size());
      for (std::size_t i = 0; i < path.size(); ++i) {
        was[i] = colour[path[i]];
        setColour(path[i], kNoId);
      }
      for (std::size_t i = 0; i < path.size(); ++i) setColour(path[i], was[i] == c ? d : c);
    }
    // The first fan vertex w on which d is free such that the fan up to w is still a fan; rotate it.
    std::size_t w = fan.size() - 1;
    for (std::size_t i = 0; i < fan.size(); ++i) {
      bool isFan = true;
      for (std::size_t j = 0; j + 1 <= i && isFan; ++j) {
        const std::uint32_t cj = colour[edge(u, fan[j + 1])];
        isFan = cj != kNoId && isFree(fan[j], cj);
      }
      if (!isFan) break;
      if (isFree(fan[i], d)) {
        w = i;
        break;
      }
    }
    std::vector<std::uint32_t> shifted(w);
    for (std::size_t i = 0; i < w; ++i) shifted[i] = colour[edge(u, fan[i + 1])];
    for (std::size_t i = 0; i < w; ++i) setColour(edge(u, fan[i + 1]), kNoId);
    for (std::size_t i = 0; i < w; ++i) setColour(edge(u, fan[i]), shifted[i]);
    setColour(edge(u, fan[w]), d);
  }
  // Misra-Gries may use maxDegree + 1 colours where maxDegree would do (an even cycle, any bipartite graph):
  // try to empty the last colour, moving each of its exchanges to a colour free at both ends, or free at one
  // end after swapping an alternating chain of two colours from the other (as the fan step does). Every
  // move keeps the colouring proper, so the bound holds whatever happens.
  const auto emptyLastColour = [&](std::uint32_t last) {
    for (std::uint32_t e = 0; e < m; ++e) {
      if (colour[e] != last) continue;
      const std::uint32_t u = g.exchanges[e].a, v = g.exchanges[e].b;
      bool moved = false;
      for (std::uint32_t c = 0; c < last && !moved; ++c)
        if (isFree(u, c) && isFree(v, c)) setColour(e, c), moved = true;
      for (std::uint32_t a = 0; a < last && !moved; ++a) {
        if (!isFree(u, a)) continue;
        for (std::uint32_t b = 0; b < last && !moved; ++b) {
          if (b == a || !isFree(v, b)) continue;
          // The a/b chain from v (it starts with v's a-edge); if it does not reach u, swapping it frees a at
          // v.
          path.clear();
          std::uint32_t x = v, col = a;
          bool reachesU = false;
          for (;;) {
            const std::uint32_t f = at[std::size_t(x) * colours + col];
            if (f == kNoId) break;
            path.push_back(f);
            x = other(f, x);
            if (x == u) reachesU = true;
            col = col == a ? b : a;
          }
          if (reachesU) continue;
          std::vector<std::uint32_t> was(path.size());
          for (std::size_t i = 0; i < path.size(); ++i) {
            was[i] = colour[path[i]];
            setColour(path[i], kNoId);
          }
          for (std::size_t i = 0; i < path.size(); ++i) setColour(path[i], was[i] == a ? b : a);
          setColour(e, a);
          moved = true;
        }
      }
      if (!moved) return false;
    }
    return true;
  };
  std::uint32_t used = 0;
  for (std::uint32_t e = 0; e < m; ++e) used = std::max(used, colour[e] + 1);
  while (used > 1 && used >= g.maxDegree + 1 && emptyLastColour(used - 1)) --used;

  g.cycleCount = 0;
  for (std::uint32_t e = 0; e < m; ++e) {
    g.exchanges[e].cycle = colour[e];
    g.cycleCount = std::max(g.cycleCount, colour[e] + 1);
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
