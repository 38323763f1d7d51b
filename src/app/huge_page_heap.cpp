// Huge pages for the heap of a process that forks many runs (huge_page_heap.hpp).
#include "huge_page_heap.hpp"

#include <unistd.h>

#include <cstdlib>
#include <string>

namespace crossplan::app {

void reexec_with_huge_page_heap(char** argv) {
  constexpr const char* kTunable = "glibc.malloc.hugetlb";
  const char* skip = std::getenv("CROSSPLAN_NO_HUGE_PAGES");
  if (skip != nullptr && std::string(skip) == "1") {
    return;
  }
  const char* current = std::getenv("GLIBC_TUNABLES");
  std::string tunables = current == nullptr ? "" : current;
  if (tunables.find(kTunable) != std::string::npos) {
    return;  // set already (by us, before this exec, or by the user)
  }
  tunables += (tunables.empty() ? "" : ":") + std::string(kTunable) + "=1";
  if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) {
    return;
  }
  execv("/proc/self/exe", argv);  // returns only on failure: go on as we are
}

}  // namespace crossplan::app
