#pragma once
/// \file Parallel.h
/// How many threads the engine's parallel steps use (issue 20 item 5), and the one way they run work on
/// them: `runParts` hands parts 0 .. parts-1 to std::threads, the caller's own thread taking part 0.
///
/// The count is the process's: `setThreadCount` (harley's `--threads N`) if set, else the environment's
/// HARLEY_THREADS, else the machine's cores. One thread means every step runs as it did before, in order.
/// Each parallel step is exact: it gives the result its sequential run gives (the same parse, order and
/// file), except the triangulation, whose triangles are the same Delaunay triangles numbered otherwise
/// (triangulate/ParallelDelaunay.h).

#include <cstddef>
#include <functional>

namespace harley {

/// The thread count the parallel steps use: at least 1.
unsigned threadCount();
/// Sets the process's thread count (0: back to HARLEY_THREADS or the machine's cores).
void setThreadCount(unsigned threads);
/// The thread count HARLEY_THREADS asks for (0 when unset); throws std::invalid_argument naming the
/// variable when it is set to anything but a positive integer.
unsigned threadCountFromEnvironment();

/// Runs work(part) for every part in [0, parts): part 0 on the calling thread, each other on a thread of
/// its own, and returns when all are done. An exception thrown by a part is rethrown here (the lowest
/// part's, when several throw) after every part has finished.
void runParts(std::size_t parts, const std::function<void(std::size_t part)>& work);

/// [begin, end) of part `part` when `count` items are cut into `parts` nearly equal parts.
inline std::size_t partBegin(std::size_t count, std::size_t parts, std::size_t part) {
  return count / parts * part + (part < count % parts ? part : count % parts);
}

}  // namespace harley
