// Fuzz target: the writers' number formatting (core/io/NumberFormat). Each 8 bytes of the input are a
// double and a 64-bit integer (the same bits); formatReal17 must write what std::to_chars(general, 17)
// writes, formatInt what std::to_chars writes, and both must stay within kNumberRoom.
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "io/NumberFormat.h"

namespace {

[[noreturn]] void fail(const char* what, std::uint64_t bits) {
  std::fprintf(stderr, "NumberFormatFuzz: %s for bits 0x%016llx\n", what,
               static_cast<unsigned long long>(bits));
  std::abort();
}

void check(std::uint64_t bits) {
  double real;
  std::memcpy(&real, &bits, sizeof real);
  char ours[harley::kNumberRoom], theirs[64];
  const char* end = harley::formatReal17(ours, real);
  const char* expected =
      std::to_chars(theirs, theirs + sizeof theirs, real, std::chars_format::general, 17).ptr;
  if (end - ours != expected - theirs || std::memcmp(ours, theirs, static_cast<std::size_t>(end - ours)) != 0)
    fail("formatReal17 differs from std::to_chars", bits);
  const auto integer = static_cast<long long>(bits);
  end = harley::formatInt(ours, integer);
  expected = std::to_chars(theirs, theirs + sizeof theirs, integer).ptr;
  if (end - ours != expected - theirs || std::memcmp(ours, theirs, static_cast<std::size_t>(end - ours)) != 0)
    fail("formatInt differs from std::to_chars", bits);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (std::size_t at = 0; at + 8 <= size; at += 8) {
    std::uint64_t bits;
    std::memcpy(&bits, data + at, sizeof bits);
    check(bits);
  }
  if (size % 8 != 0) {  // the tail, zero-extended
    std::uint64_t bits = 0;
    std::memcpy(&bits, data + size - size % 8, size % 8);
    check(bits);
  }
  return 0;
}
