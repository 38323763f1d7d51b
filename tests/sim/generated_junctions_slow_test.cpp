// Closed-loop properties on junctions crossplan was never tuned for (issue 8, "Generality, not
// tuning"): random T junctions, four-way priority junctions and 3-, 4- and 5-arm roundabouts from
// tools/gen_junction (random arm angles, radii, speed limits; Bernoulli flows of SUMO-default-ish
// drivers: decel 4.5, sigma 0.5, 20 % vans 7 m long), the ego on a road that must yield. Over
// nets x seeds: no crash (ours or SUMO's), no foe emergency brake (braking harder than the
// vType's decel), goal reached, and time to goal at most twice that of SUMO's own driver for the
// same vehicle on the same net and SUMO seed (tools/sumo_driver_time; where SUMO's driver never
// gets through, only the goal counts).
//
// CI runs kNetsPerLayout x kSeedsPerNet per layout (a few minutes on 2 cores). A bigger local
// sweep: CROSSPLAN_GENERATED_NETS=5 CROSSPLAN_GENERATED_SEEDS=10; CROSSPLAN_GENERATED_FIRST_SEED=N
// starts the SUMO seeds of every net at N (default 1; e.g. 101 for traffic no one has tuned on,
// the nets stay the same) and CROSSPLAN_GENERATED_FIRST_NET=N the nets; CROSSPLAN_GENERATED_SET=
// "planner.dt_s=1;planner.episodes=1000" passes settings to every run; CROSSPLAN_GENERATED_KEEP=DIR
// keeps every scenario and run there (default: only the table, in the test's output). The known
// failures (below) name runs of the CI set at default settings; they are excepted whatever the
// settings, every other run must have every property.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "crossplan/core/text.hpp"
#include "crossplan/sim/scenario.hpp"
#include "sim/support/generated_junctions.hpp"
#include "sim/support/run_binary.hpp"

namespace crossplan::sim::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kNetsPerLayout = 2;  // CROSSPLAN_GENERATED_NETS overrides
constexpr int kSeedsPerNet = 2;    // CROSSPLAN_GENERATED_SEEDS overrides
// tools/gen_junction gives every vehicle decel 4.5 m/s²; braking harder is SUMO's emergency
// braking. Used only while summary.json has no foe_emergency_brakes (issue 8 item 7).
constexpr double kGeneratedDecelMps2 = 4.5;
constexpr double kMaxTimeRatio = 2.0;
// Every run compares at the lateral comfort of netconvert's turn speeds (which SUMO's own driver
// follows; the --sumocfg default), not Table 1's 0.5 m/s² (a scenario.ini's default).
const std::string kComparisonSetting =
    "model.a_lat_max_mps2=" + core::format_double(kSumoTurnLateralAccelMps2);

const std::vector<JunctionLayout>& layouts() {
  static const std::vector<JunctionLayout> all = {
      {"tee", 0}, {"fourway", 0}, {"roundabout", 3}, {"roundabout", 4}, {"roundabout", 5}};
  return all;
}

std::vector<std::string> settings_from_env() {
  std::vector<std::string> args;
  const char* text = std::getenv("CROSSPLAN_GENERATED_SET");
  std::istringstream items(text == nullptr ? "" : text);
  std::string item;
  while (std::getline(items, item, ';')) {
    if (!item.empty()) {
      args.insert(args.end(), {"--set", item});
    }
  }
  return args;
}

struct JunctionRun {
  JunctionLayout layout;
  int net = 0;
  int seed = 0;
  ProcessResult process;
  nlohmann::json summary;  // null unless crossplan exited 0
  nlohmann::json sumo;     // SUMO's own driver (tools/sumo_driver_time)

  std::string reproduce() const {
    std::ostringstream out;
    out << "tools/gen_junction --layout " << layout.kind;
    if (layout.kind == "roundabout") {
      out << " --arms " << layout.arms;
    }
    out << " --seed " << net << " --out /tmp/g && tools/crossplan run /tmp/g --seed " << seed
        << " --set " << kComparisonSetting;
    for (const std::string& setting : settings_from_env()) {
      out << (setting == "--set" ? " --set " : setting);
    }
    return out.str();
  }
  bool ran() const { return process.exit_status == 0 && summary.is_object(); }
  int foe_emergency_brakes() const {
    if (summary.contains("foe_emergency_brakes")) {
      return summary["foe_emergency_brakes"].get<int>();
    }
    return summary["max_foe_decel_mps2"].get<double>() > kGeneratedDecelMps2 + 0.01 ? 1 : 0;
  }
  std::optional<double> time_s() const {
    if (!summary["time_to_goal_s"].is_number()) {
      return std::nullopt;
    }
    return summary["time_to_goal_s"].get<double>();
  }
  std::optional<double> sumo_time_s() const {
    if (!sumo.is_object() || !sumo["time_to_goal_s"].is_number()) {
      return std::nullopt;
    }
    return sumo["time_to_goal_s"].get<double>();
  }
};

JunctionRun run_one(const JunctionLayout& layout, int net, int seed, const fs::path& scenario,
                    const fs::path& out) {
  JunctionRun run{layout, net, seed, {}, {}, {}};
  std::vector<std::string> args = {
      "run",        scenario.string(), "--seed", std::to_string(seed), "--out",
      out.string(), "--quiet",         "--set",  kComparisonSetting};
  const auto extra = settings_from_env();
  args.insert(args.end(), extra.begin(), extra.end());
  run.process = run_crossplan(args);
  if (run.process.exit_status == 0) {
    run.summary = read_json(out / "summary.json");
    run.sumo = sumo_driver_time(scenario, out / "paths.json", seed);
  }
  return run;
}

std::vector<JunctionRun> sweep() {
  const int nets = env_count("CROSSPLAN_GENERATED_NETS", kNetsPerLayout);
  const int seeds = env_count("CROSSPLAN_GENERATED_SEEDS", kSeedsPerNet);
  const int first_net = env_count("CROSSPLAN_GENERATED_FIRST_NET", 1);
  const int first_seed = env_count("CROSSPLAN_GENERATED_FIRST_SEED", 1);
  const char* keep = std::getenv("CROSSPLAN_GENERATED_KEEP");
  const fs::path root = keep != nullptr && *keep != '\0' ? fs::path(keep) : fresh_dir("generated");
  std::vector<JunctionRun> runs;
  for (const auto& layout : layouts()) {
    for (int net = first_net; net < first_net + nets; ++net) {
      const fs::path scenario = root / (layout.name() + "_net" + std::to_string(net));
      generate_junction(layout, net, scenario);
      for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
        runs.push_back(
            run_one(layout, net, seed, scenario, scenario / ("run_seed" + std::to_string(seed))));
      }
    }
  }
  if (keep == nullptr || *keep == '\0') {
    fs::remove_all(root);
  }
  return runs;
}

double median(std::vector<double> v) {
  if (v.empty()) {
    return std::nan("");
  }
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// One line per run, then per layout: runs, crashes, foe emergency brakes, goal rate, median time
// to goal beside SUMO's own driver's, median of the runs' planning ms median / p95.
void print_table(const std::vector<JunctionRun>& runs) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  for (const auto& r : runs) {
    out << r.layout.name() << " net " << r.net << " seed " << r.seed << ": ";
    if (!r.ran()) {
      out << "crossplan exit " << r.process.exit_status << "\n";
      continue;
    }
    const auto t = r.time_s();
    const auto ts = r.sumo_time_s();
    out << r.summary["outcome"].get<std::string>() << " t " << (t ? *t : -1.0) << " s, SUMO "
        << (ts ? *ts : -1.0) << " s, max foe decel "
        << r.summary["max_foe_decel_mps2"].get<double>() << ", plan ms "
        << r.summary["planning_ms_median"].get<double>() << "\n";
  }
  for (const auto& layout : layouts()) {
    int n = 0, crashes = 0, brakes = 0, goals = 0;
    std::vector<double> t, ts, pm, pp;
    for (const auto& r : runs) {
      if (r.layout.name() != layout.name() || !r.ran()) {
        n += r.layout.name() == layout.name();
        continue;
      }
      ++n;
      crashes += r.summary["crashed"].get<bool>() || r.summary["sumo_collisions"].get<int>() > 0;
      brakes += r.foe_emergency_brakes() > 0;
      goals += r.summary["outcome"] == "goal";
      if (r.time_s()) {
        t.push_back(*r.time_s());
      }
      if (r.sumo_time_s()) {
        ts.push_back(*r.sumo_time_s());
      }
      pm.push_back(r.summary["planning_ms_median"].get<double>());
      pp.push_back(r.summary["planning_ms_p95"].get<double>());
    }
    out << layout.name() << ": runs " << n << ", crashes " << crashes
        << ", runs with a foe emergency brake " << brakes << ", goal " << goals << "/" << n
        << ", median time to goal " << median(t) << " s (SUMO's driver " << median(ts)
        << " s), planning ms median " << median(pm) << " / p95 " << median(pp) << "\n";
  }
  std::cout << out.str();
}

// A run of the CI set (default settings) on which a property is known to fail, with the reason.
// The property stays enforced on every other run; a known failure is listed in the output, and a
// known failure that no longer fails is reported so that it can be removed.
struct KnownFailure {
  const char* layout;  // JunctionLayout::name()
  int net;
  int seed;
  const char* reason;
  bool matches(const JunctionRun& r) const {
    return r.layout.name() == layout && r.net == net && r.seed == seed;
  }
};

struct Property {
  const char* name;
  std::function<std::string(const JunctionRun&)> failure;  // empty when the run has the property
  std::vector<KnownFailure> known_failures;
};

std::string crash(const JunctionRun& r) {
  if (r.summary["crashed"].get<bool>() || r.summary["sumo_collisions"].get<int>() > 0) {
    return r.summary.dump();
  }
  if (r.sumo["sumo_collisions"].get<int>() > 0) {
    return "SUMO's own driver collided: " + r.sumo.dump();
  }
  return "";
}

std::string emergency_brake(const JunctionRun& r) {
  return r.foe_emergency_brakes() > 0 ? r.summary.dump() : "";
}

std::string no_goal(const JunctionRun& r) {
  return r.summary["outcome"] == "goal" ? "" : r.summary.dump();
}

std::string slower_than_twice_sumo(const JunctionRun& r) {
  const auto t = r.time_s();
  const auto ts = r.sumo_time_s();
  if (!ts) {
    // No reference: SUMO's own driver of the vehicle never got through (it waited for a gap in
    // the dense priority flow until the time limit; fourway nets 1, 3 and 5 at seed 4). The run
    // must still reach the goal (goal_reached); the ratio has nothing to compare with.
    return "";
  }
  if (!t || *t > kMaxTimeRatio * *ts) {
    return "time " + (t ? std::to_string(*t) : std::string("none")) + " s vs SUMO's " +
           std::to_string(*ts) + " s";
  }
  return "";
}

void check(const std::vector<JunctionRun>& runs, const Property& property) {
  std::vector<std::string> failures;
  std::ostringstream known;
  for (const auto& run : runs) {
    const std::string why =
        run.ran()
            ? property.failure(run)
            : "crossplan exit " + std::to_string(run.process.exit_status) + ": " + run.process.err;
    const auto exception =
        std::find_if(property.known_failures.begin(), property.known_failures.end(),
                     [&](const KnownFailure& k) { return k.matches(run); });
    if (exception != property.known_failures.end() && run.ran()) {
      known << "  " << run.reproduce() << "  -> "
            << (why.empty() ? "now passes: remove the known failure (" : "known failure (")
            << exception->reason << ")\n";
    } else if (!why.empty()) {
      failures.push_back(run.reproduce() + "  -> " + why);
    }
  }
  std::ostringstream list;
  for (const auto& f : failures) {
    list << "  " << f << "\n";
  }
  ::testing::Test::RecordProperty(property.name, static_cast<int>(failures.size()));
  std::cout << property.name << ": " << failures.size() << " of " << runs.size()
            << " runs fail, known failures:\n"
            << known.str();
  EXPECT_TRUE(failures.empty()) << property.name << ": " << failures.size() << " of " << runs.size()
                                << " runs fail:\n"
                                << list.str();
}

// Every property is enforced on every run but the named known failures. Since 22 Dec 14:15 UTC
// (defaults others_follow_krauss = 1, sumo_bodies = 1, others_speed_factor_jitter_sd = 0.05, CI's
// 20 runs): no crash, every goal within twice SUMO's driver's time, a foe brakes harder than its
// decel in the two runs listed below (100 runs: 0 crashes, 3 runs with a foe emergency brake, 100
// goals; docs/results.md § 5i). Before (Table 1's IDM following, centreline bodies), measured 22
// Dec 07:28 UTC (main 878af28 with the defaults of SUMO's driver rules: others' speed rules, tau
// from SUMO, yield to approaching; CI's 20 runs): no crash, every goal within twice SUMO's driver's
// time; a foe brakes harder than its decel in the run listed below. On the bigger sweep
// (CROSSPLAN_GENERATED_NETS=5 CROSSPLAN_GENERATED_SEEDS=4, 100 runs): 1 crash, 3 runs with a foe
// emergency brake, 99 goals (the Table 1 rules for the others, model.others_speed_cap=0
// others_minor_link_approach=0 others_speed_factor_sd=0 others_tau_from_sumo=0
// others_yield_to_approaching=0: 2, 5 and 97). Roundabout3 net 2 seed 2 (a ring car put on the
// exit at the ego's arm, P = 1, braked at 9 m/s2) passed with those rules; with Krauss following it
// is back (listed). The 100 runs' others (22 Dec 09:00, main afcce52): the crash, roundabout5 net 5
// seed 1, is a ring car 20 m behind another that the IDM predicts to brake where SUMO's driver
// holds its speed, so the filter put P = 0.97 on its exit before the ego's entry (passes with
// model.others_follow_krauss=1, see model_config.hpp); roundabout4 net 5 seed 3 (5.7 m/s2) is a
// ring car slower than any particle's speed factor lets it be on the ring (8.5 of 11.1 m/s, the
// clamp is 0.8), believed to exit before the ego (P = 1), which stayed behind the 7.5 m/s ego and
// braked for it and its exit.
const std::vector<KnownFailure>& emergency_brake_failures() {
  static const std::vector<KnownFailure> all = {
      {"fourway", 2, 2,
       "major-road car E_to_W.4 (straight, 13.6 m/s) braked at its decel, 4.5-4.77 m/s2, from "
       "0.1 s after the ego's front entered the junction, the car 18 m before its stop line "
       "(SUMO fcd; SUMO follows a foe on the junction as a link leader, as the model does). "
       "The model's straight hypothesis predicted that braking (4.8-5.4), but at P(straight) "
       "= 1/3 when the ego could still stop; the courtesy cost of braking just past decel (100 "
       "per (m/s2)2) was less than waiting. model.r_courtesy=300 waits, then takes 24.8 s "
       "(SUMO's driver 8.8)"},
      {"roundabout3", 2, 2,
       "ring car R1_to_R0.1 (staying on the ring, priority past the ego's entry rR2) braked "
       "7.9 -> 6.1 m/s in 0.2 s (9 m/s2) 1 m before rR2 as the ego entered at 7.5 m/s. The "
       "belief held P = 0.72 on its exit before the ego's merge, set on the approach when one "
       "measured speed 0.25 m/s below every path's prediction collapsed the weights onto the "
       "particles of one exit (paths of near-equal dynamics). The model's staying particles "
       "predicted the brake (-6.2..-9 m/s2): 0.28 x courtesy ~2000 was less than yielding's "
       "r_vel (the courtesy/waiting trade-off of fourway net 2 seed 2)"}};
  return all;
}
// The ring standoffs that missed the goal in 4 runs (the ego stood on the ring before an entry
// whose SUMO cars waited for it) are fixed (tests/model/ring_standoff_test.cpp): 22 Dec 01:45 UTC,
// 20/20 goals, no crash, the 2 e-brake runs above.
const std::vector<KnownFailure>& goal_failures() {
  static const std::vector<KnownFailure> none;
  return none;
}

// One sweep (a few minutes), every property checked on every run.
TEST(GeneratedJunctions, SafeDecisiveAndAtMostTwiceSumosOwnDriverTime) {
  const std::vector<JunctionRun> runs = sweep();
  print_table(runs);
  ASSERT_FALSE(runs.empty());
  // Always enforced: crossplan runs every generated scenario to its end (exit status 0; bad input
  // or an internal error would exit 2).
  for (const auto& run : runs) {
    EXPECT_TRUE(run.ran()) << run.reproduce() << ": exit " << run.process.exit_status << "\n"
                           << run.process.err;
  }
  check(runs, {"no_crash", crash, {}});
  check(runs, {"no_foe_emergency_brake", emergency_brake, emergency_brake_failures()});
  check(runs, {"goal_reached", no_goal, goal_failures()});
  // A run that misses the goal has no time: the same known failures.
  check(runs, {"at_most_twice_sumo_driver_time", slower_than_twice_sumo, goal_failures()});
}

}  // namespace
}  // namespace crossplan::sim::testing
