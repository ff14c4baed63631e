// Writes a Case-1 input file (a bare point cloud: "0", then n, then n lines "x y" with 17 significant
// digits, so the doubles read back exactly) of uniform points in the unit square, for timing the whole
// `harley` command on it (see docs/performance.md).
//
//   harley_bench_cli_input PATH [N = 1000000] [SEED = 12345]

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "support/Generators.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::fprintf(stderr, "usage: %s PATH [N = 1000000] [SEED = 12345]\n", argv[0]);
    return 2;
  }
  const std::string path = argv[1];
  const std::size_t n = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1000000;
  const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 12345;
  const std::vector<harley::Point2> points = harley::test::uniformPoints(n, seed);

  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    std::perror(path.c_str());
    return 1;
  }
  std::string out;
  out.reserve(64 * 1024 * 1024 < 48 * n ? 64 * 1024 * 1024 : 48 * n + 64);
  out += "0\n" + std::to_string(n) + "\n";
  char buf[64];
  auto put = [&](double v) {
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
    out.append(buf, r.ptr);
  };
  bool ok = true;
  for (const harley::Point2& p : points) {
    put(p.x);
    out += ' ';
    put(p.y);
    out += '\n';
    if (out.size() > (1u << 20)) {
      ok = ok && std::fwrite(out.data(), 1, out.size(), f) == out.size();
      out.clear();
    }
  }
  ok = ok && std::fwrite(out.data(), 1, out.size(), f) == out.size();
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) {
    std::perror(path.c_str());
    return 1;
  }
  std::printf("wrote %zu points to %s\n", n, path.c_str());
  return 0;
}
