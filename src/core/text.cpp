#include "crossplan/core/text.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "crossplan/core/error.hpp"

namespace crossplan::core {
namespace {

template <class T>
std::optional<T> to_number(std::string_view raw) {
  const std::string text = trim(raw);
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (!text.empty() && text.front() == '+') {
    ++first;  // from_chars rejects a leading '+', people write it anyway
  }
  T value{};
  const auto [end, ec] = std::from_chars(first, last, value);
  if (text.empty() || first == last || ec != std::errc() || end != last) {
    return std::nullopt;
  }
  return value;
}

template <class T>
T parse_or_throw(std::string_view text, const std::string& what, const char* kind) {
  const std::optional<T> value = to_number<T>(text);
  if (!value) {
    throw Error(what + ": '" + std::string(text) + "' is not " + kind);
  }
  return *value;
}

}  // namespace

std::optional<double> to_double(std::string_view text) {
  const std::optional<double> value = to_number<double>(text);
  if (value && !std::isfinite(*value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<int> to_int(std::string_view text) {
  return to_number<int>(text);
}

std::optional<std::uint64_t> to_uint64(std::string_view text) {
  return to_number<std::uint64_t>(text);
}

double parse_double(std::string_view text, const std::string& what) {
  const std::optional<double> value = to_double(text);
  if (!value) {
    throw Error(what + ": '" + std::string(text) + "' is not a finite number");
  }
  return *value;
}

int parse_int(std::string_view text, const std::string& what) {
  return parse_or_throw<int>(text, what, "an integer");
}

std::uint64_t parse_uint64(std::string_view text, const std::string& what) {
  return parse_or_throw<std::uint64_t>(text, what, "a non-negative integer");
}

std::string format_double(double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = text.find_last_not_of(" \t\r\n");
  return std::string(text.substr(first, last - first + 1));
}

}  // namespace crossplan::core
