#pragma once
// Command-line parsing shared by the subcommands (Boost.Program_options lives in app only).
// Every numeric option goes through number() / optional_number(): the text is parsed by
// core::parse_* (whole text, finite, no trailing junk, no sign for unsigned) and checked against
// inclusive bounds, so "--seed -1", "--seconds inf" or "--runs 1e9" are errors naming the option.

#include <boost/program_options.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace crossplan::app {

namespace po = boost::program_options;

// A numeric option "--<option>" whose value lands in `target` (its current value is the shown
// default) when it lies in [min, max]; otherwise po::notify throws core::Error naming "--<option>".
po::typed_value<std::string>* number(const std::string& option, double& target, double min,
                                     double max);
po::typed_value<std::string>* number(const std::string& option, int& target, int min, int max);
po::typed_value<std::string>* number(const std::string& option, std::uint64_t& target,
                                     std::uint64_t min, std::uint64_t max);

// The same without a shown default: `target` keeps its value unless the option is given, and
// vm.count(option) says whether it was.
po::typed_value<std::string>* given_number(const std::string& option, int& target, int min,
                                           int max);

// The same without a default: `target` stays empty unless the option is given.
po::typed_value<std::string>* optional_number(const std::string& option,
                                              std::optional<double>& target, double min,
                                              double max);
po::typed_value<std::string>* optional_number(const std::string& option, std::optional<int>& target,
                                              int min, int max);

// Parses `args` against `options`. With `positional` non-null, one positional argument (e.g.
// SCENARIO_DIR) is stored there; a second one is an error. With nullptr the command takes no
// positional argument and any is an error naming it. An unknown option is an error too. When
// "--help" is given, notify() (required options, numeric checks) is skipped so help always works.
po::variables_map parse_command_line(const std::vector<std::string>& args,
                                     const po::options_description& options,
                                     std::string* positional);

// The same with up to max_positional positional arguments (e.g. `study paper DIR`), stored in
// order in `positional`; one more is an error naming it.
po::variables_map parse_command_line(const std::vector<std::string>& args,
                                     const po::options_description& options,
                                     std::vector<std::string>& positional,
                                     std::size_t max_positional);

// parse_command_line with exactly one optional positional argument, stored in `positional`.
inline po::variables_map parse_with_positional(const std::vector<std::string>& args,
                                               const po::options_description& options,
                                               std::string& positional) {
  return parse_command_line(args, options, &positional);
}

}  // namespace crossplan::app
