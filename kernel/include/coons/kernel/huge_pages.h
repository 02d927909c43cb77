#pragma once
// Large buffers backed by transparent huge pages: on a virtual machine every fresh 4 KiB page
// costs a fault, and page faults, not the work, dominate filling buffers of tens of MB.

#include <cstddef>

namespace coons::kernel {

/// Asks the kernel to back the 2 MiB-aligned part of [p, p + bytes) with huge pages (advice
/// only: without transparent huge pages nothing changes). Buffers under 4 MiB are left alone.
void AdviseHugePages(const void* p, std::size_t bytes);

/// v.reserve(n), with huge pages advised for a large buffer before it is touched.
template <typename V>
void ReserveLarge(V& v, std::size_t n) {
  v.reserve(n);
  AdviseHugePages(v.data(), v.capacity() * sizeof(typename V::value_type));
}

}  // namespace coons::kernel
