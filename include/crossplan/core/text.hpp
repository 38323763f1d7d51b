#pragma once
// Strict text-to-number conversions for settings and data files: after trimming blanks, the
// whole text must be the number (an optional leading '+', no trailing characters, not empty,
// finite). The to_* forms return nullopt on bad text, for callers that word their own error;
// the parse_* forms throw core::Error "<what>: '<text>' is not a number" (resp. integer).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace crossplan::core {

std::optional<double> to_double(std::string_view text);
std::optional<int> to_int(std::string_view text);
std::optional<std::uint64_t> to_uint64(std::string_view text);

double parse_double(std::string_view text, const std::string& what);
int parse_int(std::string_view text, const std::string& what);
std::uint64_t parse_uint64(std::string_view text, const std::string& what);

// The same with bounds, inclusive: a number outside [min, max] throws core::Error
// "<what>: must be in [min, max], got <text>". Every numeric setting and command-line option
// goes through one of these (or check_range for values that did not come from text).
double parse_double(std::string_view text, const std::string& what, double min, double max);
int parse_int(std::string_view text, const std::string& what, int min, int max);
std::uint64_t parse_uint64(std::string_view text, const std::string& what, std::uint64_t min,
                           std::uint64_t max);

// Throws core::Error "<what>: must be in [min, max], got <value>" unless min <= value <= max
// (so also for NaN).
void check_range(double value, const std::string& what, double min, double max);

// Shortest text that parses back to exactly the same double.
std::string format_double(double value);

// Whether text is well-formed UTF-8 (no stray continuation bytes, no overlong forms, no
// surrogates, nothing above U+10FFFF).
bool is_valid_utf8(std::string_view text);

// The text without leading and trailing blanks (spaces, tabs, CR, LF).
std::string trim(std::string_view text);

}  // namespace crossplan::core
