// Issue 8 item 4: the fourway scenario with its two major-road foes 0.5–1 s earlier (departing
// 7–14 m further along their lanes) stays crash-free. With the old 50 m run-in the foes were first
// seen about 3.6 s before the junction, less than the lookahead plus the ego's time to stop.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "sim/support/run_binary.hpp"

namespace crossplan::sim::testing {
namespace {

// A copy of sumo_scenarios/fourway in `dir` with foe1 and foe2 departing `earlier_s` earlier at
// their speed limit (13.89 m/s), i.e. that much further along their lanes.
std::filesystem::path earlier_fourway(const std::filesystem::path& dir, double earlier_s) {
  const auto source = scenario_dir("fourway");
  std::filesystem::create_directories(dir);
  for (const auto& entry : std::filesystem::directory_iterator(source)) {
    std::filesystem::copy_file(entry.path(), dir / entry.path().filename());
  }
  const auto routes = dir / "fourway.rou.xml";
  std::string text = read_text(routes);
  for (const auto& [id, depart_pos] : {std::pair{"foe1", 38.0}, std::pair{"foe2", 26.0}}) {
    const std::string from = "id=\"" + std::string(id) + "\" type=\"car\" route=\"([a-z_]+)\" " +
                             "depart=\"0\" departPos=\"[0-9.]+\"";
    const std::string to = "id=\"" + std::string(id) +
                           "\" type=\"car\" route=\"$1\" depart=\"0\" " + "departPos=\"" +
                           std::to_string(depart_pos + 13.89 * earlier_s) + "\"";
    const std::string before = text;
    text = std::regex_replace(text, std::regex(from), to);
    EXPECT_NE(text, before) << id << " not found in " << routes;
  }
  std::ofstream(routes) << text;
  return dir;
}

class EarlierFoes : public ::testing::TestWithParam<std::tuple<double, int>> {};

TEST_P(EarlierFoes, FourwayStaysCrashFree) {
  const auto [earlier_s, seed] = GetParam();
  const auto dir = fresh_dir("earlier_foes_" + std::to_string(static_cast<int>(earlier_s * 10)) +
                             "_" + std::to_string(seed));
  const auto scenario = earlier_fourway(dir / "scenario", earlier_s);
  const auto out = dir / "run";
  const ProcessResult run = run_crossplan(
      {"run", scenario.string(), "--seed", std::to_string(seed), "--out", out.string(), "--quiet"});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const auto s = read_json(out / "summary.json");
  EXPECT_FALSE(s["crashed"].get<bool>()) << s.dump();
  EXPECT_EQ(s["sumo_collisions"].get<int>(), 0) << s.dump();
  EXPECT_EQ(s["outcome"], "goal") << s.dump();
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(TrackingRange, EarlierFoes,
                         ::testing::Combine(::testing::Values(0.5, 1.0), ::testing::Values(1, 2)));

}  // namespace
}  // namespace crossplan::sim::testing
