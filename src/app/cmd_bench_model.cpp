// `crossplan bench-model`: speed of the intersection POMDP (issue 4). On a scenario's path set
// (default: the bundled roundabout) with K synthetic other vehicles, it runs a closed loop in
// which the model itself is the world (truth = one particle, stepped with the planned action;
// noisy measurements of it feed the Belief) and reports per planning step the median time of
// AbtSolver::plan() and of Belief::update(), plus raw model steps per second.
#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "command_line.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/core/rng.hpp"
#include "crossplan/core/text.hpp"
#include "crossplan/model/belief.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "crossplan/sim/area.hpp"
#include "crossplan/sim/metrics.hpp"
#include "crossplan/sim/run_config.hpp"
#include "crossplan/sim/scenario.hpp"

namespace crossplan::app {
namespace {

namespace po = boost::program_options;
using sim::thread_cpu_ms;

constexpr int kMaxSteps = 100000;           // planning steps timed per case
constexpr int kMaxModelSteps = 1000000000;  // raw model steps timed per case
using Clock = std::chrono::steady_clock;

// Concatenation through a stream (GCC 12's -Wrestrict misfires on "literal" + std::string).
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

// A start state: the ego before its area entry, K others on random other paths inside the area,
// at 3..8 m/s, their boxes apart from each other and from the ego.
model::State random_start(const model::IntersectionModel& m, int others, core::Rng& rng) {
  const auto& paths = m.path_set().paths;
  const auto& ego = paths[static_cast<std::size_t>(m.ego_path())];
  model::State s;
  s.ego_p_m = std::max(0.0, ego.area_entry_m - 25.0);
  s.ego_v_mps = 6.0;
  for (int attempt = 0; attempt < 10000 && s.num_others < others; ++attempt) {
    model::OtherVehicle v;
    v.path = static_cast<std::int32_t>(rng.below(static_cast<std::uint32_t>(paths.size())));
    if (paths.size() > 1 && v.path == m.ego_path()) {
      continue;
    }
    const double hi = std::max(1.0, paths[static_cast<std::size_t>(v.path)].area_exit_m);
    v.p_m = rng.uniform(0.0, hi);
    v.v_mps = rng.uniform(3.0, 8.0);
    v.length_m = static_cast<float>(m.config().default_length_m);
    v.width_m = static_cast<float>(m.config().default_width_m);
    model::State trial = s;
    trial.others[static_cast<std::size_t>(trial.num_others)] = v;
    ++trial.num_others;
    bool clear = !m.crashed(trial);
    const auto box = m.other_box(v);
    for (int j = 0; j < s.num_others && clear; ++j) {
      clear = !geometry::overlaps(box, m.other_box(s.others[static_cast<std::size_t>(j)])) &&
              geometry::distance(box, m.other_box(s.others[static_cast<std::size_t>(j)])) > 2.0;
    }
    if (clear) {
      s = trial;
    }
  }
  if (s.num_others < others) {
    throw core::Error(
        cat("bench-model: could not place ", others, " vehicles apart from each other"));
  }
  return s;
}

// Noisy measurements of the truth's active others under the observation model.
std::vector<model::VehicleMeasurement> measure(const model::IntersectionModel& m,
                                               const model::State& truth, core::Rng& rng) {
  std::vector<model::VehicleMeasurement> out;
  const auto noise = model::MeasurementNoise::of(m.config());
  for (int i = 0; i < truth.num_others; ++i) {
    const auto& v = truth.others[static_cast<std::size_t>(i)];
    if (!v.active) {
      continue;
    }
    const model::Kinematics k =
        model::measure(m.kinematics(v), noise, [&] { return rng.normal(); });
    model::VehicleMeasurement z;
    z.id = cat("v", i);
    z.position_m = k.position_m;
    z.heading = k.heading;
    z.velocity_mps = k.velocity_mps;
    z.length_m = v.length_m;
    z.width_m = v.width_m;
    out.push_back(z);
  }
  return out;
}

struct Figures {
  std::vector<double> plan_ms;      // wall time of plan()
  std::vector<double> plan_cpu_ms;  // thread CPU time of plan()
  std::vector<double> update_ms;
  long long episodes = 0;
  int runs = 0;
  int advances = 0;  // real steps after a plan
  int reused = 0;    // ... whose observation matched a child of the tree (subtree kept)
  double model_steps_per_s = 0.0;
};

Figures bench(const model::IntersectionModel& m, const pomdp::SolverConfig& base, int others,
              int steps, int model_steps, std::uint64_t seed) {
  Figures f;
  core::Rng master(seed);
  while (static_cast<int>(f.plan_ms.size()) < steps) {
    core::Rng world = master.split();
    pomdp::SolverConfig config = base;
    config.seed = master.next();
    model::State truth = random_start(m, others, world);
    model::Belief belief(m, config.particles);
    pomdp::AbtSolver<model::IntersectionModel> solver(m, config);
    belief.update(truth.ego_p_m, truth.ego_v_mps, 0.0, measure(m, truth, world), world);
    solver.reset(belief.particles());
    ++f.runs;
    for (int k = 0; k < 40 && static_cast<int>(f.plan_ms.size()) < steps; ++k) {
      const double cpu0 = thread_cpu_ms();
      const auto plan = solver.plan();
      f.plan_cpu_ms.push_back(thread_cpu_ms() - cpu0);
      f.plan_ms.push_back(plan.elapsed_ms);
      f.episodes += plan.episodes;
      const auto result = m.step(truth, plan.action, world);
      truth = result.next_state;
      if (result.terminal) {
        break;
      }
      const auto zs = measure(m, truth, world);
      const auto start = Clock::now();
      belief.update(truth.ego_p_m, truth.ego_v_mps, m.action_accel_mps2(plan.action), zs, world);
      f.update_ms.push_back(ms_since(start));
      solver.advance(plan.action, belief.observation());
      ++f.advances;
      f.reused += solver.tree_size() > 1 ? 1 : 0;
      solver.set_root_particles(belief.particles());
    }
  }
  // Raw model steps: random actions from start states, restarting every horizon steps.
  core::Rng rng(seed ^ 0x5bd1e995ULL);
  const model::State start = random_start(m, others, rng);
  model::State s = start;
  double sink = 0.0;
  const double cpu0 = thread_cpu_ms();
  for (int i = 0; i < model_steps; ++i) {
    const auto r =
        m.step(s, static_cast<int>(rng.below(static_cast<std::uint32_t>(m.num_actions()))), rng);
    sink += r.reward;
    s = (r.terminal || i % base.horizon == base.horizon - 1) ? start : r.next_state;
  }
  const double seconds = (thread_cpu_ms() - cpu0) / 1000.0;
  f.model_steps_per_s = sink == 1.0 ? 0.0 : model_steps / seconds;  // sink keeps the loop alive
  return f;
}

// "2,6" -> {2, 6}; every item a whole number in [0, model::kMaxOthers], at least one.
std::vector<int> parse_others(const std::string& text) {
  std::vector<int> others;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    others.push_back(core::parse_int(item, "--others '" + text + "'", 0, model::kMaxOthers));
    if (comma == std::string::npos) {
      return others;
    }
    start = comma + 1;
  }
}

int run_bench_model(const std::vector<std::string>& args) {
  std::string scenario = "sumo_scenarios/roundabout";
  std::string others_text = "2,6";
  int episodes = 3000;
  int particles = 300;
  int horizon = 5;
  int steps = 40;
  int model_steps = 200000;
  std::uint64_t seed = 1;

  po::options_description options("crossplan bench-model options");
  options.add_options()("help,h", "show this help")(
      "scenario", po::value(&scenario)->default_value(scenario),
      "scenario directory (its net, junctions and ego route give the path set)")(
      "others", po::value(&others_text)->default_value(others_text),
      "comma-separated numbers of other vehicles to bench")(
      "episodes", number("episodes", episodes, 1, sim::kMaxEpisodes), "n_ep per planning step")(
      "particles", number("particles", particles, 1, sim::kMaxParticles), "n_par")(
      "horizon", number("horizon", horizon, 1, sim::kMaxHorizon), "N")(
      "steps", number("steps", steps, 1, kMaxSteps), "planning steps timed per case")(
      "model-steps", number("model-steps", model_steps, 1, kMaxModelSteps),
      "raw model steps timed per case")("seed", number("seed", seed, 0, UINT64_MAX), "master seed");
  const po::variables_map vm = parse_command_line(args, options, nullptr);
  if (vm.count("help")) {
    std::cout << "usage: crossplan bench-model [options]\n" << options;
    return 0;
  }
  const std::vector<int> others_list = parse_others(others_text);

  const sim::ScenarioSpec spec = sim::read_scenario(scenario);
  const sim::RunConfig run_config = sim::make_run_config(spec, {});  // validated
  const sim::Area area = sim::build_area(spec, sim::ego_route_edges(spec), run_config);
  const model::ModelConfig& model_config = run_config.model;
  const model::IntersectionModel m(area.paths, area.ego_path, model_config);
  pomdp::SolverConfig config;
  config.episodes_per_step = episodes;
  config.particles = particles;
  config.horizon = horizon;
  pomdp::validate(config);

  std::cout << "bench-model: scenario " << spec.name << ", " << area.paths.paths.size()
            << " paths, " << area.paths.conflicts.size() << " conflicts, ego path "
            << area.paths.paths[static_cast<std::size_t>(area.ego_path)].id << "\n"
            << "  n_ep " << episodes << ", n_par " << particles << ", N " << horizon << ", c "
            << config.ucb_c << ", dt " << model_config.dt_s << " s, single thread\n";
  std::cout << std::fixed;
  for (int others : others_list) {
    const Figures f = bench(m, config, others, steps, model_steps, seed);
    std::cout << "  others " << others << ": plan ms/step median CPU " << std::setprecision(2)
              << quantile(f.plan_cpu_ms, 0.5) << " (p10 " << quantile(f.plan_cpu_ms, 0.1)
              << ", p90 " << quantile(f.plan_cpu_ms, 0.9) << "), wall " << quantile(f.plan_ms, 0.5)
              << "; " << f.plan_ms.size() << " steps in " << f.runs << " runs; tree kept on "
              << f.reused << "/" << f.advances << " advances; belief update ms median "
              << std::setprecision(3) << quantile(f.update_ms, 0.5) << "; model steps/s (CPU) "
              << std::setprecision(0) << f.model_steps_per_s << " (" << std::setprecision(1)
              << 1e9 / f.model_steps_per_s << " ns/step)\n";
  }
  return 0;
}

const CommandRegistration kRegistration("bench-model",
                                        "time the intersection POMDP: plan ms/step, model steps/s",
                                        run_bench_model);

}  // namespace
}  // namespace crossplan::app
