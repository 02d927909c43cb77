#pragma once
// Running recursive work on a thread with a large stack, so that inputs nested as deep as a
// documented limit (csg::kMaxTreeDepth) fit in every build, including Debug builds with
// AddressSanitizer, whose frames are many times larger than optimized ones.

#include <cstddef>
#include <functional>

#include "coons/kernel/result.h"

namespace coons::kernel {

/// Stack given to work run by RunWithLargeStack: 512 MiB of address space, of which only the
/// pages the work touches are committed.
inline constexpr std::size_t kLargeStackBytes = std::size_t{512} << 20;

/// Runs `work` on a new thread with a stack of `stackBytes` and waits for it to finish; an
/// exception `work` throws is rethrown here. The caller blocks meanwhile, so nothing runs in
/// parallel; callbacks `work` makes run on that thread.
/// Errors: kInternal when the thread cannot be created (the system refuses the stack).
Status RunWithLargeStack(const std::function<void()>& work,
                         std::size_t stackBytes = kLargeStackBytes);

}  // namespace coons::kernel
