#pragma once
// Strict text-to-number conversions for settings: the whole text must be the number (no
// trailing characters, no empty text). `what` names the setting in the error message.

#include <cstdint>
#include <string>

namespace crossplan::sim {

// Throws core::Error "<what>: '<text>' is not a number" (resp. "not an integer").
double parse_double(const std::string& text, const std::string& what);
int parse_int(const std::string& text, const std::string& what);
std::uint64_t parse_uint64(const std::string& text, const std::string& what);

// Shortest text that parses back to exactly the same double.
std::string format_double(double value);

// The text without leading and trailing blanks (spaces, tabs, CR, LF).
std::string trim(const std::string& text);

}  // namespace crossplan::sim
