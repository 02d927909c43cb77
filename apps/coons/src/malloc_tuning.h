#pragma once
// Process-wide allocator settings for the `coons` tool (Linux/glibc only; a no-op elsewhere).

namespace coons::app {

/// Makes glibc's malloc suit this program's allocation pattern, before any thread starts.
///
/// Why: scene evaluation and CSG evaluation run on a thread with a large stack
/// (kernel::RunWithLargeStack). glibc gives such a thread its own arena, which grows by one
/// mprotect() per few pages and faults every 4 KiB page in separately; a 1M-element list
/// comprehension then spends about half its time in the kernel. One arena (the main one,
/// grown by sbrk), a generous top pad and transparent huge pages for the heap remove nearly
/// all of that (measured: comprehension_1m 1.5 s -> 0.55 s user+sys, same peak RSS within
/// 10 %).
///
/// glibc reads the huge-page setting only from GLIBC_TUNABLES at process start, so when the
/// environment does not carry the settings yet, this re-executes the program once (the same
/// argv, /proc/self/exe) with them added; the variable COONS_MALLOC_TUNED marks the second
/// start. Settings the user already put in GLIBC_TUNABLES come later and win. Setting
/// COONS_MALLOC_TUNED (to any value) beforehand keeps glibc's defaults. If the re-exec fails, the program
/// goes on with mallopt() settings (one arena, top pad) and without huge pages.
void TuneMalloc(char** argv);

}  // namespace coons::app
