#include "crossplan/core/error.hpp"

namespace crossplan::core {

void fail_assertion(const char* condition, const char* file, int line, const std::string& message) {
  throw InternalError(std::string(file) + ":" + std::to_string(line) + ": assertion `" + condition +
                      "` failed: " + message);
}

}  // namespace crossplan::core
