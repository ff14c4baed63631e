#pragma once
/// \file Expansion.h
/// Exact floating-point expansion arithmetic, the slow stage of the predicates (Predicates.h).
///
/// An expansion represents a real number exactly as the unevaluated sum of doubles
/// c[0] + c[1] + ... + c[n-1]. Every expansion built here is kept
///  - sorted by increasing magnitude,
///  - nonoverlapping (the lowest set bit of each component lies above the highest set bit of the one before;
///    with IEEE round-to-nearest-even they are even "strongly" nonoverlapping, which the sum relies on),
///  - free of zero components (zero elimination), so exact values with few significant bits stay short.
/// Consequently the sign of an expansion is the sign of its last (largest) component, and the empty
/// expansion is zero.
///
/// The error-free transformations below are the classical ones (Knuth's TwoSum, Dekker's TwoProduct with
/// Veltkamp's split). They are exact provided nothing overflows or underflows, and they need IEEE binary64
/// arithmetic with round-to-nearest-even and no extended precision (x86-64 SSE2 / AArch64: true by
/// default). Do not compile this with -ffast-math.
///
/// Capacities are compile-time: Expansion<N> holds at most N components in a std::array on the stack, and
/// each operation's result type is sized for its worst case (a sum of M and N components has at most M + N,
/// a product at most 2MN), so nothing is ever allocated and no bound check can fail.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace harley {

/// An exact double + double: value == head + tail, |tail| <= ulp(head) / 2, tail possibly zero.
struct TwoTerm {
  double head;
  double tail;
};

/// a + b exactly (Knuth): no precondition on the magnitudes. 6 flops.
inline TwoTerm twoSum(double a, double b) {
  const double x = a + b;
  const double bVirtual = x - a;
  const double aVirtual = x - bVirtual;
  const double bRoundoff = b - bVirtual;
  const double aRoundoff = a - aVirtual;
  return {x, aRoundoff + bRoundoff};
}

/// a - b exactly: TwoSum of a and -b (negation is exact).
inline TwoTerm twoDiff(double a, double b) { return twoSum(a, -b); }

// Why the product has two implementations: if the compiler targets hardware FMA it may contract
// `kSplitter * a - a` in the split below into one fused operation (GCC does so by default, across
// statements), which silently breaks the split. Where FMA exists the product error is therefore taken from
// a fused multiply-add, which is exact by itself and immune to contraction; elsewhere no contraction can
// happen and Dekker's method is used. The split is only defined where it is correct.
#if !defined(__FP_FAST_FMA)
/// Veltkamp's split: a == head + tail exactly, both with at most 26 significant bits (the tail's sign
/// absorbs the 27th), so any product of two halves is exact in 53 bits. The multiplier is 2^27 + 1.
inline TwoTerm split(double a) {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  const double c = kSplitter * a;
  const double aBig = c - a;
  const double hi = c - aBig;
  return {hi, a - hi};
}
#endif

/// a * b exactly: head = fl(a*b), tail = the rounding error (Dekker: recovered from the split halves).
inline TwoTerm twoProduct(double a, double b) {
  const double x = a * b;
#if defined(__FP_FAST_FMA)
  return {x, std::fma(a, b, -x)};
#else
  const TwoTerm as = split(a);
  const TwoTerm bs = split(b);
  // x - a*b == ((((x - ahi*bhi) - alo*bhi) - ahi*blo) - alo*blo), every step exact.
  const double err1 = x - as.head * bs.head;
  const double err2 = err1 - as.tail * bs.head;
  const double err3 = err2 - as.head * bs.tail;
  return {x, as.tail * bs.tail - err3};
#endif
}

namespace expansion_detail {

/// h = e + sign * f, where sign is +1 or -1 (multiplying by -1 is exact). Returns the length of h.
///
/// The components of e and f are merged by increasing magnitude and accumulated through a chain of TwoSums;
/// each rounding error that falls out of the running sum is a finished output component (Shewchuk's
/// fast-expansion-sum theorem: for strongly nonoverlapping inputs under round-to-nearest-even the outputs
/// are again strongly nonoverlapping and increasing). Zero errors are dropped. h has room for m + n
/// components and must not alias e or f.
inline int sumZeroElim(const double* e, int m, const double* f, int n, double fSign, double* h) {
  int i = 0, j = 0, k = 0;
  // Next component in magnitude order: from e, or (negated if asked) from f.
  auto next = [&]() -> double {
    if (j >= n || (i < m && std::abs(e[i]) < std::abs(f[j]))) return e[i++];
    return fSign * f[j++];
  };
  if (m + n == 0) return 0;
  double q = next();
  while (i < m || j < n) {
    const TwoTerm s = twoSum(q, next());
    if (s.tail != 0.0) h[k++] = s.tail;
    q = s.head;
  }
  if (q != 0.0) h[k++] = q;
  return k;
}

/// h = e * b. Returns the length of h (at most 2m).
///
/// Each e[i] * b is split exactly into product and error; the error is added to the running sum (whose
/// low part is then final) and the product, larger than everything so far, is added on top (Shewchuk's
/// scale-expansion; a FastTwoSum would do for that second addition, a TwoSum costs three flops more and
/// needs no magnitude argument). Zero components are dropped. h must not alias e.
inline int scaleZeroElim(const double* e, int m, double b, double* h) {
  if (m == 0 || b == 0.0) return 0;
  int k = 0;
  TwoTerm p = twoProduct(e[0], b);
  if (p.tail != 0.0) h[k++] = p.tail;
  double q = p.head;
  for (int i = 1; i < m; ++i) {
    p = twoProduct(e[i], b);
    const TwoTerm s = twoSum(q, p.tail);
    if (s.tail != 0.0) h[k++] = s.tail;
    const TwoTerm t = twoSum(p.head, s.head);
    if (t.tail != 0.0) h[k++] = t.tail;
    q = t.head;
  }
  if (q != 0.0) h[k++] = q;
  return k;
}

}  // namespace expansion_detail

/// An exact value with room for N components (see the file comment for the invariants).
/// Default construction leaves the components uninitialised on purpose: the large ones are scratch space.
template <std::size_t N>
struct Expansion {
  static constexpr std::size_t kCapacity = N;
  std::array<double, N> c;
  int length = 0;

  /// Exact sign: that of the most significant nonzero component.
  int sign() const {
    for (int i = length - 1; i >= 0; --i)
      if (c[i] != 0.0) return c[i] > 0.0 ? 1 : -1;
    return 0;
  }
  /// A double approximation (sum from the small end), for diagnostics only.
  double estimate() const {
    double s = 0.0;
    for (int i = 0; i < length; ++i) s += c[i];
    return s;
  }
};

/// The single double a as an expansion (empty if a is zero).
inline Expansion<1> makeExpansion(double a) {
  Expansion<1> r;
  r.c[0] = a;
  r.length = a != 0.0 ? 1 : 0;
  return r;
}

/// a - b exactly, as (tail, head) with zeros dropped: one component whenever the subtraction is exact
/// (e.g. integer coordinates, or Sterbenz: b/2 <= a <= 2b), none if a == b.
inline Expansion<2> exactDiff(double a, double b) {
  const TwoTerm d = twoDiff(a, b);
  Expansion<2> r;
  r.length = 0;
  if (d.tail != 0.0) r.c[r.length++] = d.tail;
  if (d.head != 0.0) r.c[r.length++] = d.head;
  return r;
}

/// a * b exactly (two components at most).
inline Expansion<2> exactProduct(double a, double b) {
  const TwoTerm p = twoProduct(a, b);
  Expansion<2> r;
  r.length = 0;
  if (p.tail != 0.0) r.c[r.length++] = p.tail;
  if (p.head != 0.0) r.c[r.length++] = p.head;
  return r;
}

template <std::size_t M, std::size_t N>
Expansion<M + N> operator+(const Expansion<M>& e, const Expansion<N>& f) {
  Expansion<M + N> h;
  h.length = expansion_detail::sumZeroElim(e.c.data(), e.length, f.c.data(), f.length, 1.0, h.c.data());
  return h;
}

template <std::size_t M, std::size_t N>
Expansion<M + N> operator-(const Expansion<M>& e, const Expansion<N>& f) {
  Expansion<M + N> h;
  h.length = expansion_detail::sumZeroElim(e.c.data(), e.length, f.c.data(), f.length, -1.0, h.c.data());
  return h;
}

template <std::size_t N>
Expansion<N> operator-(const Expansion<N>& e) {
  Expansion<N> h;
  h.length = e.length;
  for (int i = 0; i < e.length; ++i) h.c[i] = -e.c[i];
  return h;
}

/// e * b exactly.
template <std::size_t N>
Expansion<2 * N> operator*(const Expansion<N>& e, double b) {
  Expansion<2 * N> h;
  h.length = expansion_detail::scaleZeroElim(e.c.data(), e.length, b, h.c.data());
  return h;
}

/// e * f exactly, as the sum over the components of one factor of the other factor scaled by it.
/// Worst case 2MN components. The shorter factor (at run time) is the one taken apart, which minimises
/// the number of expansion sums.
template <std::size_t M, std::size_t N>
Expansion<2 * M * N> operator*(const Expansion<M>& e, const Expansion<N>& f) {
  constexpr std::size_t kOut = 2 * M * N;
  Expansion<kOut> result;
  result.length = 0;
  const bool scaleE = e.length >= f.length;  // scale e by the components of f, or the other way round
  const double* big = scaleE ? e.c.data() : f.c.data();
  const int bigLength = scaleE ? e.length : f.length;
  const double* factor = scaleE ? f.c.data() : e.c.data();
  const int factorLength = scaleE ? f.length : e.length;
  if (factorLength == 0) return result;

  // Ping-pong between result.c and spare; start in whichever makes the last sum land in result.c.
  std::array<double, kOut> spare;
  std::array<double, 2 * std::max(M, N)> scaled;
  double* cur = (factorLength - 1) % 2 == 0 ? result.c.data() : spare.data();
  double* other = cur == result.c.data() ? spare.data() : result.c.data();
  int curLength = expansion_detail::scaleZeroElim(big, bigLength, factor[0], cur);
  for (int j = 1; j < factorLength; ++j) {
    const int scaledLength = expansion_detail::scaleZeroElim(big, bigLength, factor[j], scaled.data());
    curLength = expansion_detail::sumZeroElim(cur, curLength, scaled.data(), scaledLength, 1.0, other);
    std::swap(cur, other);
  }
  result.length = curLength;
  return result;
}

}  // namespace harley
