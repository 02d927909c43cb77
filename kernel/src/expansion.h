#pragma once
// Floating-point expansion arithmetic (private to kernel): a real number held exactly as a
// sum of doubles of increasing magnitude that do not overlap, so that its sign is the sign of
// its largest component. The error-free transformations TwoSum and TwoProduct (FMA or Dekker)
// make every operation exact provided no intermediate overflows or underflows; the caller
// (predicates.cpp) guarantees that by the range of its inputs. Round-to-nearest-even IEEE
// double arithmetic without contraction (predicates.cpp is compiled with -ffp-contract=off)
// is assumed.
#include <cmath>

namespace coons::kernel::internal {

/// x + y == a + b exactly, with x = fl(a + b).
inline void TwoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bVirtual = x - a;
  const double aVirtual = x - bVirtual;
  y = (a - aVirtual) + (b - bVirtual);
}

/// x + y == a * b exactly, with x = fl(a * b): the round-off from a fused multiply-add where
/// the target has one (a library call otherwise, several times slower than Dekker's product
/// of Veltkamp halves, which is exact in the same range).
inline void TwoProduct(double a, double b, double& x, double& y) {
  x = a * b;
#if defined(__FMA__) || defined(__aarch64__)
  y = std::fma(a, b, -x);
#else
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  auto split = [](double v, double& high, double& low) {
    const double c = kSplitter * v;
    high = c - (c - v);
    low = v - high;
  };
  double ah, al, bh, bl;
  split(a, ah, al);
  split(b, bh, bl);
  y = al * bl - (((x - ah * bh) - al * bh) - ah * bl);
#endif
}

/// An expansion of at most N components, c[0] smallest; never empty (zero is {0}).
template <int N>
struct Expansion {
  double c[N];
  int n = 0;
  /// The exact sign of the represented number.
  int Sign() const { return c[n - 1] > 0.0 ? 1 : (c[n - 1] < 0.0 ? -1 : 0); }
};

/// a - b exactly, as a two-component expansion.
inline Expansion<2> Difference(double a, double b) {
  Expansion<2> r;
  double x, y;
  TwoSum(a, -b, x, y);
  if (y != 0.0) r.c[r.n++] = y;
  r.c[r.n++] = x;
  return r;
}

template <int N>
Expansion<N> Negated(Expansion<N> e) {
  for (int i = 0; i < e.n; ++i) e.c[i] = -e.c[i];
  return e;
}

/// e + f: the components of both merged by magnitude and accumulated with TwoSum, keeping
/// the non-zero round-off terms (Shewchuk's fast expansion sum with zero elimination).
template <int A, int B>
Expansion<A + B> Sum(const Expansion<A>& e, const Expansion<B>& f) {
  Expansion<A + B> h;
  int i = 0, j = 0;
  auto next = [&]() {
    if (j >= f.n || (i < e.n && std::fabs(e.c[i]) < std::fabs(f.c[j]))) return e.c[i++];
    return f.c[j++];
  };
  double q = next();
  while (i < e.n || j < f.n) {
    double x, y;
    TwoSum(q, next(), x, y);
    if (y != 0.0) h.c[h.n++] = y;
    q = x;
  }
  if (q != 0.0 || h.n == 0) h.c[h.n++] = q;
  return h;
}

/// e * b, accumulating each component's product and its round-off in turn.
template <int A>
Expansion<2 * A> Scaled(const Expansion<A>& e, double b) {
  Expansion<2 * A> h;
  double q, low;
  TwoProduct(e.c[0], b, q, low);
  if (low != 0.0) h.c[h.n++] = low;
  for (int i = 1; i < e.n; ++i) {
    double high, product, sum;
    TwoProduct(e.c[i], b, high, product);
    TwoSum(q, product, sum, low);
    if (low != 0.0) h.c[h.n++] = low;
    TwoSum(high, sum, q, low);
    if (low != 0.0) h.c[h.n++] = low;
  }
  if (q != 0.0 || h.n == 0) h.c[h.n++] = q;
  return h;
}

/// e * f for a short f (at most two components, as a Difference).
template <int A>
Expansion<4 * A> Product(const Expansion<A>& e, const Expansion<2>& f) {
  const Expansion<2 * A> first = Scaled(e, f.c[0]);
  Expansion<4 * A> r;
  if (f.n == 1) {
    r.n = first.n;
    for (int i = 0; i < first.n; ++i) r.c[i] = first.c[i];
    return r;
  }
  return Sum(first, Scaled(e, f.c[1]));
}

}  // namespace coons::kernel::internal
