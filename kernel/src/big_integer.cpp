#include "big_integer.h"

#include <algorithm>

namespace coons::kernel::internal {
namespace {

using Limbs = std::vector<std::uint32_t>;

void Trim(Limbs& a) {
  while (!a.empty() && a.back() == 0) a.pop_back();
}

int CompareMagnitude(const Limbs& a, const Limbs& b) {
  if (a.size() != b.size()) return a.size() < b.size() ? -1 : 1;
  for (std::size_t i = a.size(); i-- > 0;)
    if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
  return 0;
}

Limbs AddMagnitudes(const Limbs& a, const Limbs& b) {
  Limbs r(std::max(a.size(), b.size()) + 1, 0);
  std::uint64_t carry = 0;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    carry += (i < a.size() ? a[i] : 0u);
    carry += (i < b.size() ? b[i] : 0u);
    r[i] = static_cast<std::uint32_t>(carry);
    carry >>= 32;
  }
  r.back() = static_cast<std::uint32_t>(carry);
  Trim(r);
  return r;
}

// a - b for |a| >= |b|.
Limbs SubtractMagnitudes(const Limbs& a, const Limbs& b) {
  Limbs r(a.size(), 0);
  std::int64_t borrow = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::int64_t d = static_cast<std::int64_t>(a[i]) - (i < b.size() ? b[i] : 0u) - borrow;
    borrow = d < 0;
    r[i] = static_cast<std::uint32_t>(d + (borrow << 32));
  }
  Trim(r);
  return r;
}

}  // namespace

BigInteger::BigInteger(std::int64_t mantissa, int shift) {
  if (mantissa == 0) return;
  negative_ = mantissa < 0;
  const std::uint64_t m =
      negative_ ? 0 - static_cast<std::uint64_t>(mantissa) : static_cast<std::uint64_t>(mantissa);
  magnitude_.assign(static_cast<std::size_t>(shift / 32), 0);
  // m << (shift % 32) spans up to three limbs.
  const int r = shift % 32;
  magnitude_.push_back(static_cast<std::uint32_t>(m << r));
  magnitude_.push_back(static_cast<std::uint32_t>(r == 0 ? m >> 32 : m >> (32 - r)));
  magnitude_.push_back(r == 0 ? 0u : static_cast<std::uint32_t>(m >> (64 - r)));
  Trim(magnitude_);
}

BigInteger operator+(const BigInteger& a, const BigInteger& b) {
  BigInteger r;
  if (a.negative_ == b.negative_) {
    r.magnitude_ = AddMagnitudes(a.magnitude_, b.magnitude_);
    r.negative_ = a.negative_;
  } else if (CompareMagnitude(a.magnitude_, b.magnitude_) >= 0) {
    r.magnitude_ = SubtractMagnitudes(a.magnitude_, b.magnitude_);
    r.negative_ = a.negative_;
  } else {
    r.magnitude_ = SubtractMagnitudes(b.magnitude_, a.magnitude_);
    r.negative_ = b.negative_;
  }
  if (r.magnitude_.empty()) r.negative_ = false;
  return r;
}

BigInteger operator-(const BigInteger& a, const BigInteger& b) {
  BigInteger negated = b;
  negated.negative_ = !b.negative_ && !b.magnitude_.empty();
  return a + negated;
}

BigInteger operator*(const BigInteger& a, const BigInteger& b) {
  BigInteger r;
  if (a.magnitude_.empty() || b.magnitude_.empty()) return r;
  r.magnitude_.assign(a.magnitude_.size() + b.magnitude_.size(), 0);
  for (std::size_t i = 0; i < a.magnitude_.size(); ++i) {
    std::uint64_t carry = 0;
    for (std::size_t j = 0; j < b.magnitude_.size(); ++j) {
      carry += static_cast<std::uint64_t>(a.magnitude_[i]) * b.magnitude_[j] + r.magnitude_[i + j];
      r.magnitude_[i + j] = static_cast<std::uint32_t>(carry);
      carry >>= 32;
    }
    r.magnitude_[i + b.magnitude_.size()] = static_cast<std::uint32_t>(carry);
  }
  Trim(r.magnitude_);
  r.negative_ = a.negative_ != b.negative_;
  return r;
}

}  // namespace coons::kernel::internal
