#pragma once
// Command-line parsing shared by the subcommands (Boost.Program_options lives in app only).

#include <boost/program_options.hpp>
#include <string>
#include <vector>

namespace crossplan::app {

// Parses `args` against `options` plus one positional argument (e.g. SCENARIO_DIR), stored in
// `positional`; a second positional argument or an unknown option is an error. Returns the
// parsed map (notify() already run).
boost::program_options::variables_map parse_with_positional(
    const std::vector<std::string>& args,
    const boost::program_options::options_description& options, std::string& positional);

}  // namespace crossplan::app
