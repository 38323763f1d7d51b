// `crossplan run SCENARIO_DIR [--seed S] [--set key=value ...] [--out DIR] [--quiet]` or
// `crossplan run --sumocfg FILE --ego ID [--junctions IDS] ...`: one closed loop with SUMO
// (issues 5, 9); how SUMO is reached (embedded, sumo-gui, attached over TraCI): sumo_connection.hpp
// (issue 11). Exit 0 when the run completed, whatever its outcome; 128 + signal
// when SIGINT/SIGTERM ended it (README § Outputs, overwriting, signals and exit codes).
#include <boost/program_options.hpp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "command_line.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/core/text.hpp"
#include "crossplan/sim/episode.hpp"
#include "crossplan/sim/interrupt.hpp"
#include "crossplan/sim/run_config.hpp"
#include "crossplan/sim/scenario.hpp"
#include "crossplan/sumo/world.hpp"
#include "run_settings.hpp"
#include "sumo_connection.hpp"

namespace crossplan::app {
namespace {

namespace po = boost::program_options;

std::pair<std::string, std::string> split_assignment(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw core::Error("--set " + text + ": expected key=value (e.g. planner.episodes=1000)");
  }
  return {core::trim(text.substr(0, eq)), core::trim(text.substr(eq + 1))};
}

// SUMO's warnings and errors about the ego (crossplan runs SUMO with --no-warnings; all of them
// are in the run directory's sumo.log), on stderr.
void print_sumo_said_about_ego(const sim::RunSummary& summary, const std::string& ego,
                               const std::filesystem::path& out_dir) {
  constexpr std::size_t kMaxLines = 10;
  const std::vector<std::string>& lines = summary.sumo_said_about_ego;
  if (lines.empty()) {
    return;
  }
  std::fprintf(stderr, "crossplan run: SUMO said about the ego '%s' (all its messages: %s):\n",
               ego.c_str(), (out_dir / "sumo.log").string().c_str());
  for (std::size_t i = 0; i < lines.size() && i < kMaxLines; ++i) {
    std::fprintf(stderr, "  %s\n", lines[i].c_str());
  }
  if (lines.size() > kMaxLines) {
    std::fprintf(stderr, "  ... and %zu more\n", lines.size() - kMaxLines);
  }
}

// The command line of `crossplan run`, parsed (the options write into these fields).
struct RunCommandLine {
  std::string scenario_dir;
  std::string sumocfg;
  std::string ego;
  std::string junctions;
  std::string traffic;
  std::uint64_t seed = 1;
  std::vector<std::string> sets;
  std::string out_dir;
  std::string replay_cache;
  SumoConnectionArgs connection_args;
  po::variables_map vm;
  bool help = false;
};

po::options_description run_options_description(RunCommandLine& c) {
  po::options_description options(
      "crossplan run SCENARIO_DIR [options]\n"
      "crossplan run --sumocfg FILE --ego VEHICLE_ID [--junctions IDS] [--traffic MODE] [options]");
  options.add_options()("help,h", "this help")(
      "seed", number("seed", c.seed, 0, sumo::kMaxSeed),
      "seed of SUMO, the measurement noise and the planner")(
      "set", po::value(&c.sets)->composing(),
      "override a setting, key=value (planner.dt_s, planner.episodes, model.r_crash, ...); "
      "repeatable")("out", po::value(&c.out_dir),
                    "output directory (default runs/<scenario>-seed<S>)")(
      "quiet,q", "no progress line per planning step")(
      "sumocfg", po::value(&c.sumocfg), "run this SUMO configuration (no scenario.ini needed)")(
      "ego", po::value(&c.ego),
      "the vehicle crossplan drives: a <vehicle>, <trip> or <flow> vehicle (id f.N)")(
      "junctions", po::value(&c.junctions),
      "the area's junction ids, comma-separated (default: the first junction on the ego's "
      "route where it must yield)")(
      "traffic", po::value(&c.traffic),
      "interactive (default: SUMO's drivers react to the ego) or replay (the others replay the "
      "unmodified scenario and ignore the ego; the recording is cached, see --replay-cache)")(
      "replay-cache", po::value(&c.replay_cache),
      "directory of the cached recordings of replay traffic (default <out>/../replay_cache); "
      "runs of one scenario may share one")(
      "continue", "after the goal, let SUMO drive the ego on to the end of the scenario")(
      "overwrite", "replace an earlier run in --out (only once the new run has started)");
  add_sumo_connection_options(options, c.connection_args);
  return options;
}

// Parses args; with --help prints the options and sets `help`. Throws for bad options and for a
// missing or doubly given scenario.
void parse_run_command_line(const std::vector<std::string>& args, RunCommandLine& c) {
  const po::options_description options = run_options_description(c);
  c.vm = parse_command_line(args, options, &c.scenario_dir);
  if (c.vm.count("help")) {
    std::cout << options
              << "\nWrites DIR/summary.json, trajectory.csv, config.ini, paths.json "
                 "and status.json; tools/plot_run DIR draws the run.\n";
    c.help = true;
    return;
  }
  if (c.scenario_dir.empty() && c.sumocfg.empty()) {
    throw core::Error(
        "missing SCENARIO_DIR or --sumocfg FILE --ego ID (e.g. crossplan run "
        "sumo_scenarios/roundabout)");
  }
  if (!c.scenario_dir.empty() && !c.sumocfg.empty()) {
    throw core::Error("give either SCENARIO_DIR or --sumocfg, not both");
  }
}

// The scenario and configuration the command line runs: the scenario.ini (or --sumocfg),
// overridden by --ego, --junctions, --traffic and the --set settings in order.
std::pair<sim::ScenarioSpec, sim::RunConfig> resolve_run(const RunCommandLine& c) {
  sim::ScenarioSpec spec =
      c.sumocfg.empty() ? sim::read_scenario(c.scenario_dir)
                        : sim::scenario_from_sumocfg(c.sumocfg, c.ego, sim::split_ids(c.junctions));
  if (!c.ego.empty()) {
    spec.ego = c.ego;  // overrides the scenario.ini's
  }
  if (c.vm.count("junctions")) {
    spec.junctions = sim::split_ids(c.junctions);
  }
  if (c.vm.count("traffic")) {
    spec.traffic = sim::parse_traffic(c.traffic, "--traffic");
  }
  std::vector<std::pair<std::string, std::string>> overrides;
  for (const auto& text : c.sets) {
    auto [key, value] = split_assignment(text);
    // The traffic mode, end_s and ego_speed_mps are [scenario] keys, but --set takes them too, so
    // that a sweep can set or sweep them (`--grid scenario.traffic=interactive,replay`, also with
    // --ego-list, which has no scenario.ini).
    if (key.rfind("scenario.", 0) == 0) {
      if (key == "scenario.traffic" && c.vm.count("traffic")) {
        throw core::Error("give --traffic or --set scenario.traffic, not both");
      }
      sim::apply_scenario_setting(spec, key.substr(9), value, "--set " + key);
      continue;
    }
    overrides.emplace_back(std::move(key), std::move(value));
  }
  sim::RunConfig config = sim::make_run_config(spec, overrides);
  return {std::move(spec), std::move(config)};
}

// Prints the run's last line (unless quiet) and what SUMO said about the ego; returns the exit
// status.
// Prints the run's last line (unless quiet) and what SUMO said about the ego; returns the exit
// status.
int report_run(const sim::RunSummary& summary, const sim::ScenarioSpec& spec,
               const sim::RunOptions& run_options, bool quiet) {
  if (!quiet) {
    char min_gap[32] = "-";
    if (summary.min_gap_m) {
      std::snprintf(min_gap, sizeof min_gap, "%.2f", *summary.min_gap_m);
    }
    std::printf(
        "%s seed %llu: %s after %d planning steps, normalized reward %.1f, min gap %s m; "
        "wrote %s\n",
        summary.scenario.c_str(), static_cast<unsigned long long>(summary.seed),
        sim::to_string(summary.outcome).c_str(), summary.planning_steps, summary.normalized_reward,
        min_gap, run_options.out_dir.string().c_str());
  }
  print_sumo_said_about_ego(summary, spec.ego, run_options.out_dir);
  if (summary.outcome == sim::Outcome::kSumoClosed) {
    std::fprintf(stderr,
                 "crossplan run: SUMO closed the connection after %d planning steps; wrote %s\n",
                 summary.planning_steps, run_options.out_dir.string().c_str());
  }
  if (summary.outcome == sim::Outcome::kInterrupted) {
    std::fprintf(stderr, "crossplan run: interrupted by %s after %d planning steps; wrote %s\n",
                 sim::signal_name(sim::pending_interrupt()).c_str(), summary.planning_steps,
                 run_options.out_dir.string().c_str());
    return 128 + sim::pending_interrupt();
  }
  return 0;
}

int run_run(const std::vector<std::string>& args) {
  RunCommandLine c;
  parse_run_command_line(args, c);
  if (c.help) {
    return 0;
  }
  const auto [spec, config] = resolve_run(c);
  const std::uint64_t seed = c.seed;
  const std::string& sumocfg = c.sumocfg;
  const std::string& out_dir = c.out_dir;
  const po::variables_map& vm = c.vm;

  sim::RunOptions run_options;
  run_options.seed = seed;
  const std::string run_name =
      spec.name + (sumocfg.empty() ? "" : "-" + spec.ego) + "-seed" + std::to_string(seed);
  run_options.out_dir =
      out_dir.empty() ? std::filesystem::path("runs") / run_name : std::filesystem::path(out_dir);
  run_options.replay_cache_dir = c.replay_cache;
  run_options.continue_after_goal = vm.count("continue") > 0;
  run_options.overwrite = vm.count("overwrite") > 0;
  const bool quiet = vm.count("quiet") > 0;
  if (!quiet) {
    run_options.on_step = [](const sim::StepReport& r) {
      std::printf(
          "t=%6.2f s  ego v=%5.2f m/s  p=%6.1f m  a=%+4.1f m/s²  plan=%7.2f ms  others=%d\n",
          r.time_s, r.ego_speed_mps, r.ego_p_m, r.action_mps2, r.plan_ms, r.others);
      std::fflush(stdout);
    };
  }
  SumoConnection connection = sumo_connection_from(vm, c.connection_args, std::getenv("DISPLAY"));
  run_options.sumo_binary = connection.sumo_binary;
  run_options.sumo_extra_args = connection.sumo_extra_args;
  run_options.attach = connection.attach;
  run_options.screenshot_dir = connection.screenshot_dir;
  sumo::World& world = *connection.world;
  if (connection.gui_stays_open) {
    std::fprintf(stderr,
                 "crossplan run: sumo-gui stays open when the run ends (its files are written "
                 "then); close the window to return, or use --quit-on-end\n");
  }
  const sim::InterruptScope interrupts;  // SIGINT/SIGTERM end the run after the current step
  const sim::RunSummary summary = sim::run_episode(spec, config, run_options, world);
  return report_run(summary, spec, run_options, quiet);
}

}  // namespace

std::vector<std::pair<std::string, std::string>> effective_run_settings(
    const std::vector<std::string>& run_args) {
  RunCommandLine c;
  parse_run_command_line(run_args, c);
  if (c.help) {
    throw core::Error("effective_run_settings: --help is not a run");
  }
  const auto [spec, config] = resolve_run(c);
  return sim::effective_settings(spec, config, c.seed);
}

namespace {

const CommandRegistration kRegistration("run", "drive the ego through a SUMO scenario with ABT",
                                        run_run);

}  // namespace
}  // namespace crossplan::app
