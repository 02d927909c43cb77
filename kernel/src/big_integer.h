#pragma once
// Arbitrary-precision signed integers (private to kernel), for the exact predicates' last
// resort on inputs whose exponent range defeats expansion arithmetic: every double is an
// integer times a power of two, so a polynomial in doubles, scaled by a common power of two,
// is an integer polynomial.
#include <cstdint>
#include <vector>

namespace coons::kernel::internal {

class BigInteger {
 public:
  BigInteger() = default;
  /// mantissa * 2^shift, shift >= 0.
  BigInteger(std::int64_t mantissa, int shift);

  /// -1, 0 or +1.
  int Sign() const { return magnitude_.empty() ? 0 : (negative_ ? -1 : 1); }

  friend BigInteger operator+(const BigInteger& a, const BigInteger& b);
  friend BigInteger operator-(const BigInteger& a, const BigInteger& b);
  friend BigInteger operator*(const BigInteger& a, const BigInteger& b);

 private:
  bool negative_ = false;
  std::vector<std::uint32_t> magnitude_;  // little-endian limbs, no leading zero limb
};

}  // namespace coons::kernel::internal
