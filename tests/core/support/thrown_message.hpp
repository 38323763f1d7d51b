#pragma once
// Test helper shared by every module's tests: the message of the core::Error a callable throws.

#include <string>
#include <utility>

#include "crossplan/core/error.hpp"

namespace crossplan::test_support {

// what() of the core::Error thrown by f(), or `none` when f returns normally. Any other exception
// propagates (a test that expects a core::Error then fails loudly).
template <class F>
std::string thrown_message(F&& f, const std::string& none = "") {
  try {
    std::forward<F>(f)();
  } catch (const core::Error& e) {
    return e.what();
  }
  return none;
}

}  // namespace crossplan::test_support
