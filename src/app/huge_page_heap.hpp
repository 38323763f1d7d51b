#pragma once
// Huge pages for the heap of a process that forks many runs (`crossplan sweep`, `crossplan
// study`). glibc's malloc backs its heap with transparent huge pages when the tunable
// glibc.malloc.hugetlb=1 (glibc >= 2.35, Debian 12 has 2.36) is in GLIBC_TUNABLES at the start of
// the process; the forked runs inherit the setting. A planner run touches about 50 MB of fresh
// heap: with 4 KiB pages some 12,000 page faults (expensive in a virtual machine), with 2 MiB
// pages a quarter of them. Measured on a sweep of 6 threeway runs: 4.6 -> 3.5 s of CPU; the
// results are the same (docs/results.md § 3).

namespace crossplan::app {

// Re-executes this process (argv as main() got it) with glibc.malloc.hugetlb=1 added to
// GLIBC_TUNABLES, unless GLIBC_TUNABLES already names glibc.malloc.hugetlb (then, or if the exec
// fails, it returns and the process goes on with normal pages). Call it before the command does
// anything (no file open, no lock taken). CROSSPLAN_NO_HUGE_PAGES=1 in the environment skips it.
void reexec_with_huge_page_heap(char** argv);

}  // namespace crossplan::app
