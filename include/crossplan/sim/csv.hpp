#pragma once
// CSV as crossplan writes and reads it (RFC 4180, one record per line: writers keep line breaks
// out of fields): a sweep's results.csv and summary.csv, and the tests' reading of
// trajectory.csv.

#include <string>
#include <string_view>
#include <vector>

namespace crossplan::sim {

// One field: quoted when it holds a comma, quote, CR or LF; quotes doubled.
std::string csv_field(std::string_view text);
// One line of these fields, ending in '\n'.
std::string csv_row(const std::vector<std::string>& fields);
// One line (without its '\n'; a trailing CR is dropped) into its fields.
std::vector<std::string> parse_csv_line(std::string_view line);

}  // namespace crossplan::sim
