#pragma once
// Errors for bad input and misuse (DESIGN.md § Conventions): the message names the file, key or
// id at fault. Expected outcomes (episode results, plan status) are values, not exceptions.

#include <stdexcept>
#include <string>

namespace crossplan::core {

// Bad input from the user: a missing or malformed file, an unknown id, an impossible parameter.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// A broken invariant inside crossplan: a bug, never the user's fault.
class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& message) : std::logic_error(message) {}
};

[[noreturn]] void fail_assertion(const char* condition, const char* file, int line,
                                 const std::string& message);

}  // namespace crossplan::core

// Invariant check that stays on in release builds (cheap conditions only; not in hot loops).
#define CROSSPLAN_ASSERT(condition, message)                                        \
  do {                                                                              \
    if (!(condition)) {                                                             \
      ::crossplan::core::fail_assertion(#condition, __FILE__, __LINE__, (message)); \
    }                                                                               \
  } while (false)
