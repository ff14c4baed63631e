// METIS 5.1 (Debian's libmetis) on the dual graph, as the fourth partitioning type and the benchmark's
// reference.
#include <metis.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "partition/Bisection.h"
#include "util/Errors.h"

namespace harley {

static_assert(sizeof(idx_t) >= sizeof(std::int32_t), "METIS must be built with at least 32-bit indices");

std::vector<std::uint32_t> metisPartition(const DualGraph& g, std::span<const std::uint32_t> weight,
                                          std::uint32_t parts, MetisScheme scheme, double tolerance) {
  const std::uint32_t n = g.vertexCount();
  if (parts == 0) throw ImpossibleRequest("METIS: the number of parts must be at least 1");
  // METIS_PartGraphKway crashes or fails on one part, and both entry points misbehave with more parts than
  // vertices: answer the first ourselves and refuse the second.
  if (parts == 1) return std::vector<std::uint32_t>(n, 0);
  if (parts > n)
    throw ImpossibleRequest("cannot split " + std::to_string(n) + " cells into " + std::to_string(parts) +
                            " parts");
  if (n > static_cast<std::uint64_t>(INT32_MAX) || g.adjacency.size() > static_cast<std::uint64_t>(INT32_MAX))
    throw std::invalid_argument("METIS: the graph is too large for 32-bit indices");

  std::vector<idx_t> xadj(g.offsets.begin(), g.offsets.end());
  std::vector<idx_t> adjncy(g.adjacency.begin(), g.adjacency.end());
  std::vector<idx_t> vwgt(weight.begin(), weight.end());
  bool unit = true;
  for (const std::uint32_t w : weight) unit = unit && w == 1;
  idx_t nvtxs = static_cast<idx_t>(n), ncon = 1, nparts = static_cast<idx_t>(parts), objval = 0;
  std::vector<idx_t> part(n, 0);
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_NUMBERING] = 0;
  // As gpmetis calls the library: the tolerance as the load imbalance factor (1 + ufactor / 1000) and no
  // ubvec, the seed left to METIS (its default is fixed, so the same partition on every run). Before, a seed
  // of 1 and an ubvec of 1 + tolerance gave other cuts than gpmetis -ufactor on the same graph (3elt into two
  // parts: 100 against gpmetis's 115; either can be the better one, but the METIS type is to be METIS's).
  options[METIS_OPTION_UFACTOR] = static_cast<idx_t>(std::lround(1000.0 * tolerance));
  const int status =
      scheme == MetisScheme::KWay
          ? METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), unit ? nullptr : vwgt.data(),
                                nullptr, nullptr, &nparts, nullptr, nullptr, options, &objval, part.data())
          : METIS_PartGraphRecursive(&nvtxs, &ncon, xadj.data(), adjncy.data(), unit ? nullptr : vwgt.data(),
                                     nullptr, nullptr, &nparts, nullptr, nullptr, options, &objval,
                                     part.data());
  if (status != METIS_OK)
    throw GeometryError(std::string("METIS failed (") +
                        (status == METIS_ERROR_MEMORY  ? "out of memory"
                         : status == METIS_ERROR_INPUT ? "bad input"
                                                       : "error") +
                        ")");
  return std::vector<std::uint32_t>(part.begin(), part.end());
}

}  // namespace harley
