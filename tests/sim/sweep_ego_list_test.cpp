// `crossplan sweep --ego-list FILE` (issue 10: "a grid can also sweep scenarios (... or a
// `--sumocfg/--ego` list file)"): the file's format and errors, the runs it expands to, its
// results.csv columns, its sweep-plan.json record and the Slurm task's arguments.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/support/thrown_message.hpp"
#include "crossplan/sim/slurm_job.hpp"
#include "crossplan/sim/sweep.hpp"
#include "crossplan/sim/sweep_ego_list.hpp"
#include "crossplan/sim/sweep_plan.hpp"
#include "crossplan/sim/sweep_results.hpp"
#include "sim/support/run_binary.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;
using test_support::thrown_message;

// A directory with two (empty) sumocfg files, a/x.sumocfg and b/y.sumocfg, and `list` as egos.txt.
fs::path list_dir(const std::string& name, const std::string& list) {
  const fs::path dir = testing::fresh_dir("EgoList_" + name);
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  std::ofstream(dir / "a" / "x.sumocfg") << "<configuration/>\n";
  std::ofstream(dir / "b" / "y.sumocfg") << "<configuration/>\n";
  fs::create_directories(dir / "my runs" / "#1");
  std::ofstream(dir / "my runs" / "#1" / "z.sumocfg") << "<configuration/>\n";
  std::ofstream(dir / "egos.txt") << list;
  return dir;
}

TEST(EgoList, ReadsCasesWithCommentsAndPathsRelativeToTheFile) {
  const fs::path dir = list_dir("read",
                                "# candidates\n"
                                "\n"
                                "a/x.sumocfg   car_1\n"
                                "  b/../b/y.sumocfg\tcar_2 J1,J2   # two junctions\n"
                                "\"my runs/#1/z.sumocfg\" \"car 3\"  # quoted: blanks and #\n");
  const auto cases = read_ego_list(dir / "egos.txt");
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(cases[2], (EgoCase{(dir / "my runs" / "#1" / "z.sumocfg").string(), "car 3", ""}));
  EXPECT_EQ(cases[0], (EgoCase{(dir / "a" / "x.sumocfg").string(), "car_1", ""}));
  EXPECT_EQ(cases[1], (EgoCase{(dir / "b" / "y.sumocfg").string(), "car_2", "J1,J2"}));
  EXPECT_TRUE(fs::path(cases[0].sumocfg).is_absolute());
}

TEST(EgoList, BadLinesAreRefusedNamingFileAndLine) {
  const auto error = [](const std::string& list) {
    const fs::path dir = list_dir("bad", list);
    return thrown_message([&] { read_ego_list(dir / "egos.txt"); }, "no error");
  };
  EXPECT_NE(error("# c\na/x.sumocfg\n").find("egos.txt:2: expected SUMOCFG EGO [JUNCTIONS], got 1"),
            std::string::npos);
  EXPECT_NE(error("a/x.sumocfg e J extra\n").find("egos.txt:1: expected SUMOCFG EGO"),
            std::string::npos);
  EXPECT_NE(error("a/x.sumocfg e\nc/z.sumocfg e\n").find("egos.txt:2: c/z.sumocfg: no such file"),
            std::string::npos);
  EXPECT_NE(error("a/x.sumocfg e\nb/y.sumocfg e\n./a/x.sumocfg e\n")
                .find("egos.txt:3: the same case as line 1"),
            std::string::npos);
  EXPECT_NE(error("a/x.sumocfg e J1,J1\n").find("egos.txt:1: junctions J1,J1: 'J1' appears twice"),
            std::string::npos);
  EXPECT_NE(error("a e\n").find("egos.txt:1: a: no such file"), std::string::npos);  // a directory
  EXPECT_NE(error("a/x.sumocfg e J1,\n").find("egos.txt:1: junctions J1,: an empty item"),
            std::string::npos);
  EXPECT_NE(error("# nothing\n\n").find("egos.txt: no case"), std::string::npos);
  EXPECT_NE(error("\"a/x.sumocfg e\n").find("egos.txt:1: a '\"' without its closing '\"'"),
            std::string::npos);
  EXPECT_NE(thrown_message([] {
              read_ego_list("/nonexistent/egos.txt");
            }).find("--ego-list /nonexistent/egos.txt: cannot read"),
            std::string::npos);
}

TEST(EgoList, CasesTakeTheScenariosPlaceInThePlanAndTheResultsColumns) {
  SweepSpec spec;
  spec.egos = {{"/s/run.sumocfg", "car_1", ""}, {"/s/run.sumocfg", "car_2", "J1,J2"}};
  spec.ego_list = "/s/egos.txt";
  spec.axes = {parse_grid_axis("planner.kind=abt,gap")};
  spec.seeds = {1, 2};
  const auto runs = spec.runs();
  ASSERT_EQ(runs.size(), 8u);  // cases outermost, then the axes, then the seeds
  EXPECT_EQ(runs[0].id, "run-car_1__planner.kind=abt__seed1");
  EXPECT_EQ(runs[0].scenario, "run-car_1");
  EXPECT_EQ(runs[3].id, "run-car_1__planner.kind=gap__seed2");
  EXPECT_EQ(runs[4].id, "run-car_2-J1_J2__planner.kind=abt__seed1");
  ASSERT_TRUE(runs[4].ego_case.has_value());
  EXPECT_EQ(*runs[4].ego_case, spec.egos[1]);
  EXPECT_EQ(spec.key_columns(),
            (std::vector<std::string>{"sumocfg", "ego", "junctions", "planner.kind"}));

  // results.csv: the case's columns after `scenario`.
  const fs::path file = testing::fresh_dir("EgoList_results") / "results.csv";
  {
    SweepResults results(file, spec.key_columns());
    results.append(runs[4], 0, "", nlohmann::json::object());
  }
  const auto rows = testing::read_csv(file);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("scenario"), "run-car_2-J1,J2");
  EXPECT_EQ(rows[0].at("sumocfg"), "/s/run.sumocfg");
  EXPECT_EQ(rows[0].at("ego"), "car_2");
  EXPECT_EQ(rows[0].at("junctions"), "J1,J2");
  EXPECT_EQ(rows[0].at("planner.kind"), "abt");

  // Not both kinds of scenario; two cases with one label are refused (the ids would clash).
  SweepSpec both = spec;
  both.scenarios = {"/s/dir"};
  EXPECT_NE(thrown_message([&] { both.runs(); }).find("not both"), std::string::npos);
  // Two cases with one label (the same stem and ego in other directories) are told apart by
  // their directories' names; the others keep their short names.
  SweepSpec same_label = spec;
  same_label.egos = {{"/m/s/run.sumocfg", "car_1", ""},
                     {"/m/t/run.sumocfg", "car_1", ""},
                     {"/m/t/run.sumocfg", "car_2", ""}};
  const auto distinct = same_label.runs();
  ASSERT_EQ(distinct.size(), 12u);
  EXPECT_EQ(distinct[0].id, "s_run-car_1__planner.kind=abt__seed1");
  EXPECT_EQ(distinct[0].scenario, "s_run-car_1");
  EXPECT_EQ(distinct[4].id, "t_run-car_1__planner.kind=abt__seed1");
  EXPECT_EQ(distinct[8].scenario, "t_run-car_2");  // one depth for all, so names line up
  // Scenario directories of one name likewise.
  SweepSpec dirs;
  dirs.scenarios = {"x/a/roundabout", "x/b/roundabout/", "threeway"};
  dirs.seeds = {1};
  const auto dir_runs = dirs.runs();
  ASSERT_EQ(dir_runs.size(), 3u);
  EXPECT_EQ(dir_runs[0].id, "a_roundabout__seed1");
  EXPECT_EQ(dir_runs[1].id, "b_roundabout__seed1");
  EXPECT_EQ(dir_runs[2].id, "threeway__seed1");
  EXPECT_EQ(dir_runs[0].scenario, "x/a/roundabout");  // the column keeps the path as given
  // Only the same directory twice still clashes.
  dirs.scenarios = {"x/a/roundabout", "x/a/roundabout"};
  EXPECT_NE(thrown_message([&] { dirs.runs(); }).find("share the id"), std::string::npos);

  // sweep-plan.json keeps the cases; a changed list is another sweep.
  const SweepPlan plan{spec, 2};
  const SweepPlan back = plan_from_json(nlohmann::json::parse(to_json(plan).dump()), "test");
  EXPECT_EQ(back.spec.egos, spec.egos);
  EXPECT_EQ(back.spec.ego_list, spec.ego_list);
  const fs::path dir = testing::fresh_dir("EgoList_plan");
  check_or_record_plan(dir, spec, 2);
  SweepSpec changed = spec;
  changed.egos[1].junctions = "J1";
  EXPECT_NE(thrown_message([&] {
              check_or_record_plan(dir, changed, 2);
            }).find("the --ego-list cases differ"),
            std::string::npos);

  // A Slurm array task runs the same sweep from the same list file.
  const auto args = sweep_arguments(spec, "/out", 1);
  ASSERT_GE(args.size(), 3u);
  EXPECT_EQ(args[1], "--ego-list");
  EXPECT_EQ(args[2], "/s/egos.txt");
}

}  // namespace
}  // namespace crossplan::sim
