#include "malloc_tuning.h"

#include <cstdlib>  // defines __GLIBC__ on glibc

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <unistd.h>

#include <string>
#endif

namespace coons::app {

#if defined(__linux__) && defined(__GLIBC__)
namespace {

// 256 MiB: address space reserved by sbrk ahead of need; pages are touched (and counted in
// RSS) only when used.
constexpr const char* kTopPad = "268435456";
constexpr int kTopPadBytes = 268435456;

}  // namespace

void TuneMalloc(char** argv) {
  if (std::getenv("COONS_MALLOC_TUNED") == nullptr) {
    std::string tunables =
        std::string("glibc.malloc.arena_max=1:glibc.malloc.hugetlb=1:glibc.malloc.top_pad=") +
        kTopPad;
    if (const char* user = std::getenv("GLIBC_TUNABLES"); user && *user) {
      tunables += ':';
      tunables += user;  // later entries win
    }
    if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) == 0 &&
        setenv("COONS_MALLOC_TUNED", "1", 1) == 0) {
      execv("/proc/self/exe", argv);
    }
    // exec failed (no /proc, say): fall through to what mallopt can still set.
    setenv("COONS_MALLOC_TUNED", "1", 1);
    mallopt(M_ARENA_MAX, 1);
    mallopt(M_TOP_PAD, kTopPadBytes);
  }
}

#else

void TuneMalloc(char**) {}

#endif

}  // namespace coons::app
