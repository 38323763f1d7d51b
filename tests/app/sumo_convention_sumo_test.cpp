// SUMO's batch calling convention (issue 10): sumo-tools' own runSeeds.py drives crossplan
// unchanged, `APP -c CFG --seed N --output-prefix P` per seed.
#include <gtest/gtest.h>

#include "app/support/app_process.hpp"

namespace crossplan::app {
namespace {

namespace fs = std::filesystem;
using testing::quoted;

TEST(SumoConvention, RunSeedsPyDrivesCrossplanUnchanged) {
  const fs::path dir = testing::fresh_dir("SumoConvention_runSeeds");
  const std::string scenario = (testing::source_dir() / "sumo_scenarios" / "threeway").string();
  const auto r = testing::run_command(
      "cd " + quoted(dir.string()) +
      " && SUMO_HOME=/usr/share/sumo /usr/bin/python3 /usr/share/sumo/tools/runSeeds.py -k " +
      quoted(scenario + "/scenario.ini") + " -a " + quoted(testing::crossplan_binary()) +
      " --seeds 1:3 --threads 2 -p SEED. 2>&1");
  // runSeeds.py of SUMO 1.15 exits 1 whatever happens (its main() returns None, and
  // `if not main(...): sys.exit(1)`), with sumo as with crossplan: the outputs are the oracle.
  (void)r.status;
  for (int seed : {1, 2}) {
    const fs::path out = dir / (std::to_string(seed) + ".crossplan");
    ASSERT_TRUE(fs::exists(out / "summary.json")) << out << "\n" << r.output;
    const auto summary = testing::read_json(out / "summary.json");
    EXPECT_EQ(summary["seed"], seed);
    EXPECT_EQ(summary["outcome"], "goal");
  }
  EXPECT_FALSE(fs::exists(dir / "3.crossplan"));  // 1:3 is Python's range
}

TEST(SumoConvention, ASumocfgWithoutEgoIsRefusedWithAHint) {
  const auto r = testing::run_command(quoted(testing::crossplan_binary()) +
                                      " -c sumo_scenarios/threeway/threeway.sumocfg --seed 1");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("needs to know the ego"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace crossplan::app
