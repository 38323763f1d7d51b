// Every command's command line is strict (issue 13): numeric options go through one parser with
// bounds (no nan/inf, no trailing junk, no negative unsigned), extra positional arguments and
// unknown options are refused, each with exit 2 and a message naming the option or argument.
// Runs the crossplan binary (label sumo: it links libsumo); none of these cases starts SUMO.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/support/run_binary.hpp"

namespace crossplan::sim::testing {
namespace {

void expect_usage_error(const std::vector<std::string>& args, const std::string& needle) {
  std::string command;
  for (const auto& a : args) {
    command += " " + a;
  }
  SCOPED_TRACE("crossplan" + command);
  const ProcessResult r = run_crossplan(args);
  EXPECT_EQ(r.exit_status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "want '" << needle << "' in: " << r.err;
}

std::string roundabout() {
  return scenario_dir("roundabout").string();
}

TEST(CommandLine, NegativeSeedIsRefusedByEveryCommand) {
  expect_usage_error({"run", roundabout(), "--seed", "-1"}, "--seed");
  expect_usage_error({"bench-world", roundabout(), "--seed", "-1"}, "--seed");
  expect_usage_error({"bench-pomdp", "--problem", "tiger", "--seed", "-1"}, "--seed");
  expect_usage_error({"bench-model", "--seed", "-1"}, "--seed");
  expect_usage_error({"run", roundabout(), "--seed", "2147483648"}, "--seed");  // SUMO's int
}

TEST(CommandLine, NonFiniteAndJunkNumbersAreRefused) {
  expect_usage_error({"bench-world", roundabout(), "--seconds", "inf"}, "--seconds");
  expect_usage_error({"bench-world", roundabout(), "--seconds", "nan"}, "--seconds");
  expect_usage_error({"bench-world", roundabout(), "--repeat", "3x"}, "--repeat");
  expect_usage_error({"bench-pomdp", "--problem", "tiger", "--runs", "1e9"}, "--runs");
  expect_usage_error({"bench-pomdp", "--problem", "tiger", "--deadline-ms", "inf"},
                     "--deadline-ms");
  expect_usage_error({"bench-pomdp", "--problem", "tiger", "--ucb-c", "-1"}, "--ucb-c");
  expect_usage_error({"bench-pomdp", "--problem", "tiger", "--backup", "median"}, "--backup");
  expect_usage_error({"bench-model", "--episodes", "2147483647"}, "--episodes");
  expect_usage_error({"bench-model", "--particles", "0"}, "--particles");
  expect_usage_error({"bench-geometry", "--queries", "1.5"}, "--queries");
  expect_usage_error({"bench-geometry", "--runs", "0"}, "--runs");
  expect_usage_error({"paths", roundabout(), "--run-in", "1e300"}, "--run-in");
  expect_usage_error({"paths", roundabout(), "--run-out", "-5"}, "--run-out");
}

TEST(CommandLine, EmptyOrMalformedOthersListIsRefused) {
  expect_usage_error({"bench-model", "--others", ""}, "--others");
  expect_usage_error({"bench-model", "--others", " , "}, "--others");
  expect_usage_error({"bench-model", "--others", "2,x"}, "--others");
  expect_usage_error({"bench-model", "--others", "2,999"}, "--others");
}

TEST(CommandLine, ExtraPositionalArgumentsAreRefusedByEveryCommand) {
  expect_usage_error({"bench-pomdp", "--problem", "tiger", "foo", "bar"}, "'foo'");
  expect_usage_error({"bench-model", "foo"}, "'foo'");
  expect_usage_error({"bench-geometry", "foo"}, "'foo'");
  expect_usage_error({"version", "foo"}, "'foo'");
  expect_usage_error({"version", "--bogus"}, "bogus");
  expect_usage_error({"run", roundabout(), "extra"}, "'extra'");
  expect_usage_error({"paths", roundabout(), "extra"}, "'extra'");
  expect_usage_error({"bench-world", roundabout(), "extra"}, "'extra'");
  expect_usage_error({"sweep", roundabout(), "extra"}, "'extra'");
  expect_usage_error({"report", roundabout(), "extra"}, "'extra'");
  expect_usage_error({"study", "paper", roundabout(), "extra"}, "'extra'");
  expect_usage_error({"study", "paper", roundabout(), "--out", "x", "--seeds", "0"}, "--seeds");
}

TEST(CommandLine, HelpStillWorksWithRequiredOptions) {
  const ProcessResult r = run_crossplan({"bench-pomdp", "--help"});
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("--problem"), std::string::npos);
}

}  // namespace
}  // namespace crossplan::sim::testing
