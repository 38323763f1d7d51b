#include "crossplan/sim/text.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "crossplan/core/error.hpp"

namespace crossplan::sim {
namespace {

template <class T>
T parse_number(const std::string& raw, const std::string& what, const char* kind) {
  const std::string text = trim(raw);
  T value{};
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (!text.empty() && text.front() == '+') {
    ++first;  // from_chars rejects a leading '+', people write it anyway
  }
  const auto [end, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc() || end != last) {
    throw core::Error(what + ": '" + raw + "' is not " + kind);
  }
  return value;
}

}  // namespace

double parse_double(const std::string& text, const std::string& what) {
  const double value = parse_number<double>(text, what, "a number");
  if (!std::isfinite(value)) {
    throw core::Error(what + ": '" + text + "' is not a finite number");
  }
  return value;
}

int parse_int(const std::string& text, const std::string& what) {
  return parse_number<int>(text, what, "an integer");
}

std::uint64_t parse_uint64(const std::string& text, const std::string& what) {
  return parse_number<std::uint64_t>(text, what, "a non-negative integer");
}

std::string format_double(double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) {
    return {};
  }
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

}  // namespace crossplan::sim
