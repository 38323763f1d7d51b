#include "crossplan/core/text.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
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

void check_range(double value, const std::string& what, double min, double max) {
  if (!(value >= min && value <= max)) {
    throw Error(what + ": must be in [" + format_double(min) + ", " + format_double(max) +
                "], got " + format_double(value));
  }
}

double parse_double(std::string_view text, const std::string& what, double min, double max) {
  const double value = parse_double(text, what);
  if (!(value >= min && value <= max)) {
    throw Error(what + ": must be in [" + format_double(min) + ", " + format_double(max) +
                "], got " + trim(text));
  }
  return value;
}

int parse_int(std::string_view text, const std::string& what, int min, int max) {
  const std::optional<int> value = to_int(text);
  if (!value) {
    // Distinguish "too large for int" from "not an integer" for the message.
    if (to_number<long long>(text) || to_number<unsigned long long>(text)) {
      throw Error(what + ": must be in [" + std::to_string(min) + ", " + std::to_string(max) +
                  "], got " + trim(text));
    }
    throw Error(what + ": '" + std::string(text) + "' is not an integer");
  }
  if (*value < min || *value > max) {
    throw Error(what + ": must be in [" + std::to_string(min) + ", " + std::to_string(max) +
                "], got " + trim(text));
  }
  return *value;
}

std::uint64_t parse_uint64(std::string_view text, const std::string& what, std::uint64_t min,
                           std::uint64_t max) {
  const std::optional<std::uint64_t> value = to_uint64(text);
  if (!value) {
    // "-1" is an integer, just not one of ours (a negative seed, a negative count).
    throw Error(what + ": '" + std::string(text) + "' is not " +
                (to_number<long long>(text)
                     ? "in [" + std::to_string(min) + ", " + std::to_string(max) + "]"
                     : std::string("a non-negative integer")));
  }
  if (*value < min || *value > max) {
    throw Error(what + ": must be in [" + std::to_string(min) + ", " + std::to_string(max) +
                "], got " + trim(text));
  }
  return *value;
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

bool is_valid_utf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    int extra = 0;
    std::uint32_t code = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xe0) == 0xc0) {
      extra = 1;
      code = c & 0x1fu;
    } else if ((c & 0xf0) == 0xe0) {
      extra = 2;
      code = c & 0x0fu;
    } else if ((c & 0xf8) == 0xf0) {
      extra = 3;
      code = c & 0x07u;
    } else {
      return false;
    }
    if (i + static_cast<std::size_t>(extra) >= text.size()) {
      return false;  // truncated sequence
    }
    for (int k = 1; k <= extra; ++k) {
      const auto d = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      if ((d & 0xc0) != 0x80) {
        return false;
      }
      code = (code << 6) | (d & 0x3fu);
    }
    constexpr std::uint32_t kMin[] = {0, 0x80, 0x800, 0x10000};
    if (code < kMin[extra] || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) {
      return false;
    }
    i += static_cast<std::size_t>(extra) + 1;
  }
  return true;
}

}  // namespace crossplan::core
