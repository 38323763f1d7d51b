#include "crossplan/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>

#include "crossplan/core/error.hpp"
#include "crossplan/sim/run_config.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;

class ScenarioTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("crossplan_scenario_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "sumo");
    write("sumo/x.net.xml", "<net/>");
    write("sumo/a.rou.xml",
          "<routes><route id=\"r1\" edges=\"E1 E2  E3\"/>"
          "<vehicle id=\"ego\" route=\"r1\" depart=\"0\"/>"
          "<vehicle id=\"inline\" depart=\"0\"><route edges=\"A B\"/></vehicle>"
          "<vehicle id=\"bad\" route=\"nowhere\" depart=\"0\"/></routes>");
    write("sumo/b.rou.xml", "<routes><vehicle id=\"other\" route=\"r1\" depart=\"1\"/></routes>");
    write("sumo/x.sumocfg",
          "<configuration><input><net-file value=\"x.net.xml\"/>"
          "<route-files value=\"a.rou.xml, b.rou.xml\"/></input></configuration>");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  std::string error_of(const fs::path& path) {
    try {
      read_scenario(path);
    } catch (const core::Error& error) {
      return error.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(ScenarioTest, ReadsScenarioAndSettings) {
  write("scenario.ini",
        "; a comment line\n"
        "[scenario]\n"
        "sumocfg = sumo/x.sumocfg   ; relative to this file\n"
        "ego = ego                  ; the planner's vehicle\n"
        "junctions = J1, J2,J3\n"
        "ego_speed_mps = 7.5\n"
        "end_s = 45\n"
        "traffic = replay\n"
        "[planner]                  ; any planner key\n"
        "episodes = 1000\n"
        "[model]\n"
        "r_crash = 1e6 ; big\n");
  const ScenarioSpec spec = read_scenario(dir_);
  EXPECT_EQ(spec.name, dir_.filename().string());
  EXPECT_EQ(spec.dir, fs::absolute(dir_).lexically_normal());
  EXPECT_EQ(spec.sumocfg, spec.dir / "sumo" / "x.sumocfg");
  EXPECT_EQ(spec.net_file, spec.dir / "sumo" / "x.net.xml");
  ASSERT_EQ(spec.route_files.size(), 2u);
  EXPECT_EQ(spec.route_files[1], spec.dir / "sumo" / "b.rou.xml");
  EXPECT_EQ(spec.ego, "ego");
  EXPECT_EQ(spec.junctions, (std::vector<std::string>{"J1", "J2", "J3"}));
  EXPECT_DOUBLE_EQ(spec.ego_speed_mps, 7.5);
  EXPECT_DOUBLE_EQ(spec.end_s, 45.0);
  EXPECT_EQ(spec.traffic, Traffic::kReplay);
  EXPECT_EQ(spec.settings, (std::map<std::string, std::string>{{"planner.episodes", "1000"},
                                                               {"model.r_crash", "1e6"}}));
  EXPECT_EQ(ego_route_edges(spec), (std::vector<std::string>{"E1", "E2", "E3"}));
  ScenarioSpec other = spec;
  other.ego = "inline";
  EXPECT_EQ(ego_route_edges(other), (std::vector<std::string>{"A", "B"}));
  // The same through the .ini path itself; defaults for the optional keys.
  write("min.ini", "[scenario]\nsumocfg = sumo/x.sumocfg\nego = other\n");
  const ScenarioSpec minimal = read_scenario(dir_ / "min.ini");
  EXPECT_TRUE(minimal.junctions.empty());
  EXPECT_DOUBLE_EQ(minimal.ego_speed_mps, 8.0);
  EXPECT_DOUBLE_EQ(minimal.end_s, 60.0);
  EXPECT_EQ(minimal.traffic, Traffic::kInteractive);
  EXPECT_TRUE(minimal.settings.empty());
  EXPECT_EQ(ego_route_edges(minimal), (std::vector<std::string>{"E1", "E2", "E3"}));
}

TEST_F(ScenarioTest, ErrorsNameTheCulprit) {
  EXPECT_NE(error_of(dir_ / "nope").find("nope"), std::string::npos);
  EXPECT_NE(error_of(dir_).find("scenario.ini"), std::string::npos);

  write("scenario.ini", "[scenario]\nsumocfg = sumo/x.sumocfg\nego = ego\nspeed = 3\n");
  EXPECT_NE(error_of(dir_).find("unknown key 'speed'"), std::string::npos) << error_of(dir_);

  write("scenario.ini", "[scenario]\nsumocfg = sumo/missing.sumocfg\nego = ego\n");
  EXPECT_NE(error_of(dir_).find("missing.sumocfg"), std::string::npos);

  write("scenario.ini", "[scenario]\nego = ego\n");
  EXPECT_NE(error_of(dir_).find("no sumocfg"), std::string::npos);

  write("scenario.ini", "[scenario]\nsumocfg = sumo/x.sumocfg\n");
  EXPECT_NE(error_of(dir_).find("no ego"), std::string::npos);

  write("scenario.ini", "[scenario]\nsumocfg = sumo/x.sumocfg\nego = e\nend_s = soon\n");
  EXPECT_NE(error_of(dir_).find("end_s"), std::string::npos);

  write("scenario.ini", "[scenario]\nsumocfg = sumo/x.sumocfg\nego = e\ntraffic = recorded\n");
  EXPECT_NE(error_of(dir_).find("[scenario] traffic 'recorded': expected interactive or replay"),
            std::string::npos)
      << error_of(dir_);

  write("scenario.ini", "[scenario\nsumocfg = sumo/x.sumocfg\n");
  EXPECT_NE(error_of(dir_).find("scenario.ini:1"), std::string::npos) << error_of(dir_);

  write("scenario.ini", "[planner]\nepisodes = 3\n");
  EXPECT_NE(error_of(dir_).find("no [scenario]"), std::string::npos);

  // A .sumocfg where a scenario is expected: the way to run it, not an ini parse error.
  EXPECT_NE(error_of(dir_ / "sumo/x.sumocfg")
                .find("is a SUMO configuration, not a scenario.ini: run "
                      "it with --sumocfg"),
            std::string::npos)
      << error_of(dir_ / "sumo/x.sumocfg");

  write("sumo/x.sumocfg", "<configuration><input><route-files value=\"a.rou.xml\"/></input>");
  write("scenario.ini", "[scenario]\nsumocfg = sumo/x.sumocfg\nego = ego\n");
  EXPECT_NE(error_of(dir_).find("malformed XML"), std::string::npos) << error_of(dir_);

  write("sumo/x.sumocfg",
        "<configuration><input><net-file value=\"x.net.xml\"/>"
        "<route-files value=\"gone.rou.xml\"/></input></configuration>");
  EXPECT_NE(error_of(dir_).find("gone.rou.xml"), std::string::npos);
}

// `--set scenario.end_s=...` (issue 10: a sweep over real scenarios, which have no scenario.ini,
// must be able to set the time limit) goes through the same bounds as the ini's key.
TEST(ApplyScenarioSetting, SetsTheNumericAndTrafficKeysWithinTheirBounds) {
  ScenarioSpec spec;
  apply_scenario_setting(spec, "end_s", "90", "--set scenario.end_s");
  apply_scenario_setting(spec, "ego_speed_mps", "5.5", "--set scenario.ego_speed_mps");
  apply_scenario_setting(spec, "traffic", "replay", "--set scenario.traffic");
  EXPECT_EQ(spec.end_s, 90.0);
  EXPECT_EQ(spec.ego_speed_mps, 5.5);
  EXPECT_EQ(spec.traffic, Traffic::kReplay);
  const auto error = [&](const std::string& key, const std::string& value) {
    try {
      apply_scenario_setting(spec, key, value, "--set scenario." + key);
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("end_s", "0").find("--set scenario.end_s"), std::string::npos);
  EXPECT_NE(error("end_s", "soon").find("--set scenario.end_s"), std::string::npos);
  EXPECT_NE(error("ego_speed_mps", "71").find("--set scenario.ego_speed_mps"), std::string::npos);
  EXPECT_NE(error("ego", "x").find("scenario.ego cannot be set here"), std::string::npos)
      << error("ego", "x");
  EXPECT_EQ(spec.end_s, 90.0);  // unchanged by the refused values
}

// Issue 13 "Misleading": a BOM, ';' inside a value, and paths that are not readable files.
TEST_F(ScenarioTest, BomSemicolonsAndNonFilesAreHandled) {
  write("scenario.ini", "\xEF\xBB\xBF[scenario]\nsumocfg = sumo/x.sumocfg\nego = e;go ; comment\n");
  EXPECT_EQ(read_scenario(dir_).ego, "e;go");

  fs::create_directories(dir_ / "sumo" / "dir.sumocfg");
  write("scenario.ini", "[scenario]\nsumocfg = sumo/dir.sumocfg\nego = ego\n");
  EXPECT_NE(error_of(dir_).find("is a directory"), std::string::npos) << error_of(dir_);

  ASSERT_EQ(mkfifo((dir_ / "sumo" / "fifo.sumocfg").c_str(), 0600), 0);
  write("scenario.ini", "[scenario]\nsumocfg = sumo/fifo.sumocfg\nego = ego\n");
  EXPECT_NE(error_of(dir_).find("FIFO"), std::string::npos) << error_of(dir_);

  fs::create_symlink("loop.sumocfg", dir_ / "sumo" / "loop.sumocfg");
  write("scenario.ini", "[scenario]\nsumocfg = sumo/loop.sumocfg\nego = ego\n");
  EXPECT_NE(error_of(dir_).find("symlink loop"), std::string::npos) << error_of(dir_);

  write("scenario.ini", "[scenario]\nsumocfg = /dev/zero\nego = ego\n");
  EXPECT_NE(error_of(dir_).find("character device"), std::string::npos) << error_of(dir_);
}

TEST_F(ScenarioTest, EgoRouteErrors) {
  write("scenario.ini", "[scenario]\nsumocfg = sumo/x.sumocfg\nego = ghost\n");
  ScenarioSpec spec = read_scenario(dir_);
  try {
    ego_route_edges(spec);
    FAIL() << "no error for a missing ego";
  } catch (const core::Error& error) {
    EXPECT_NE(std::string(error.what()).find("'ghost'"), std::string::npos);
  }
  spec.ego = "bad";
  try {
    ego_route_edges(spec);
    FAIL() << "no error for a missing route";
  } catch (const core::Error& error) {
    EXPECT_NE(std::string(error.what()).find("'nowhere'"), std::string::npos);
  }
}

// A run without a scenario.ini (`--sumocfg`, a user's city) drives with SUMO's turn comfort
// (netconvert's 5.5 m/s², kSumoTurnLateralAccelMps2); a scenario.ini (the paper's scenarios)
// keeps Table 1's 0.5; --set wins over both.
TEST_F(ScenarioTest, ASumocfgRunHasSumosTurnComfortAScenarioIniThePapers) {
  const ScenarioSpec city = scenario_from_sumocfg(dir_ / "sumo" / "x.sumocfg", "ego", {});
  EXPECT_DOUBLE_EQ(make_run_config(city, {}).model.a_lat_max_mps2, 5.5);
  EXPECT_DOUBLE_EQ(make_run_config(city, {{"model.a_lat_max_mps2", "0.5"}}).model.a_lat_max_mps2,
                   0.5);
  write("scenario.ini", "[scenario]\nsumocfg = sumo/x.sumocfg\nego = ego\n");
  EXPECT_DOUBLE_EQ(make_run_config(read_scenario(dir_), {}).model.a_lat_max_mps2, 0.5);
  write("scenario.ini",
        "[scenario]\nsumocfg = sumo/x.sumocfg\nego = ego\n[model]\n"
        "a_lat_max_mps2 = 5.5\n");
  EXPECT_DOUBLE_EQ(make_run_config(read_scenario(dir_), {}).model.a_lat_max_mps2, 5.5);
}

// Issue 13 item 1: SUMO 1.15 aborts with an exception of no known type on a path that is not
// UTF-8; the scenario reader refuses it first, naming the file.
TEST_F(ScenarioTest, ANonUtf8PathIsRefusedNamingIt) {
  fs::create_directories(dir_ / "bad\xffname");
  fs::copy(dir_ / "sumo", dir_ / "bad\xffname", fs::copy_options::recursive);
  write("scenario.ini", "[scenario]\nsumocfg = bad\xffname/x.sumocfg\nego = ego\n");
  const std::string error = error_of(dir_);
  EXPECT_NE(error.find("not valid UTF-8"), std::string::npos) << error;
  EXPECT_NE(error.find("bad\xffname"), std::string::npos) << error;
  try {
    scenario_from_sumocfg(dir_ / "bad\xffname" / "x.sumocfg", "ego", {});
    FAIL() << "accepted";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("not valid UTF-8"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace crossplan::sim
