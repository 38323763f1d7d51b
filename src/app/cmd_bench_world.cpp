// `crossplan bench-world`: the cost of the sumo::World port per SUMO step, embedded (libsumo) and
// remote (libtraci): start, step(), and what the closed loop reads each step (vehicles() plus
// every vehicle's acceleration, set_speed of the ego). Median over repeated runs. With
// --traci-port: one run as a client of a SUMO another program steps too (attach mode; step()
// then includes waiting for the other clients).
#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "command_line.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/sim/scenario.hpp"
#include "crossplan/sumo/world.hpp"

namespace crossplan::app {
namespace {

namespace po = boost::program_options;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct RunCost {
  double start_ms = 0.0;
  double step_ms = 0.0;     // per SUMO step
  double observe_ms = 0.0;  // per SUMO step: vehicles(), accelerations, set_speed
  double mean_vehicles = 0.0;
};

RunCost measure(sumo::World& world, const sim::ScenarioSpec& spec, const sumo::WorldOptions& w,
                double seconds) {
  RunCost cost;
  auto t0 = Clock::now();
  world.start(w);
  cost.start_ms = ms_since(t0);
  double step_ms = 0.0;
  double observe_ms = 0.0;
  std::size_t vehicle_sum = 0;
  int steps = 0;
  bool controlled = false;
  double checksum = 0.0;  // keeps the reads from being optimized away
  while (world.time_s() < seconds - 1e-9) {
    t0 = Clock::now();
    world.step();
    step_ms += ms_since(t0);
    t0 = Clock::now();
    const auto vehicles = world.vehicles();
    for (const auto& v : vehicles) {
      checksum += v.centre_m.x() + world.acceleration_mps2(v.id);
      if (v.id == spec.ego) {
        if (!controlled) {
          world.take_control(v.id);
          controlled = true;
        }
        world.set_speed(v.id, spec.ego_speed_mps);
      }
    }
    observe_ms += ms_since(t0);
    vehicle_sum += vehicles.size();
    ++steps;
  }
  world.close();
  if (steps > 0) {
    cost.step_ms = step_ms / steps;
    cost.observe_ms = observe_ms / steps;
    cost.mean_vehicles = static_cast<double>(vehicle_sum) / steps + 0.0 * checksum;
  }
  return cost;
}

int run_bench_world(const std::vector<std::string>& args) {
  po::options_description options("crossplan bench-world SCENARIO_DIR [options]");
  std::string scenario;
  std::string which = "both";
  int repeat = 5;
  std::optional<double> seconds_option;
  std::uint64_t seed = 1;
  int traci_port = 0;
  int client_order = 1;
  double traci_timeout_s = 10.0;
  options.add_options()("help,h", "show this help")(
      "world", po::value(&which)->default_value(which), "libsumo, libtraci or both")(
      "repeat", number("repeat", repeat, 1, 1000), "runs per world (median reported)")(
      "seconds", optional_number("seconds", seconds_option, 0.001, sim::kMaxEndS),
      "simulated seconds per run (default: the scenario's end_s)")(
      "seed", number("seed", seed, 0, sumo::kMaxSeed), "SUMO seed")(
      "traci-port", given_number("traci-port", traci_port, 1, 65535),
      "instead: one run as a client of a SUMO running with --remote-port P (another program "
      "steps it too; it must run the scenario with --step-length 0.1)")(
      "client-order", number("client-order", client_order, 1, 1000),
      "with --traci-port: this client's order")(
      "traci-timeout", number("traci-timeout", traci_timeout_s, 0.001, 3600.0),
      "with --traci-port: how long to try to reach SUMO (s)");
  const po::variables_map vm = parse_command_line(args, options, &scenario);
  if (vm.count("help")) {
    std::cout << options << "\n";
    return 0;
  }
  if (scenario.empty()) {
    throw core::Error("missing SCENARIO_DIR (e.g. sumo_scenarios/roundabout_random)");
  }
  if (which != "libsumo" && which != "libtraci" && which != "both") {
    throw core::Error("--world '" + which + "': expected libsumo, libtraci or both");
  }
  const sim::ScenarioSpec spec = sim::read_scenario(scenario);
  const double seconds = seconds_option.value_or(spec.end_s);

  std::cout << "scenario " << spec.name << ", " << seconds << " s simulated per run, seed " << seed
            << ", median of " << repeat << " runs\n"
            << std::left << std::setw(10) << "world" << std::right << std::setw(12) << "start ms"
            << std::setw(12) << "step ms" << std::setw(14) << "observe ms" << std::setw(12)
            << "vehicles"
            << "\n";
  const bool attached = vm.count("traci-port") > 0;
  if (attached) {
    repeat = 1;  // the attached SUMO's run is one (its other clients step it)
  }
  for (const std::string name : {"libsumo", "libtraci", "attached"}) {
    if (attached != (name == "attached") || (!attached && which != "both" && which != name)) {
      continue;
    }
    auto world = name == "libsumo" ? sumo::make_libsumo_world() : sumo::make_libtraci_world();
    sumo::WorldOptions w{spec.sumocfg, 0.1, seed, {}};
    if (attached) {
      w.attach = sumo::TraciAttach{"localhost", traci_port, client_order, traci_timeout_s};
    }
    std::vector<double> start_ms, step_ms, observe_ms;
    double vehicles = 0.0;
    for (int r = 0; r < repeat; ++r) {
      const RunCost c = measure(*world, spec, w, seconds);
      start_ms.push_back(c.start_ms);
      step_ms.push_back(c.step_ms);
      observe_ms.push_back(c.observe_ms);
      vehicles = c.mean_vehicles;
    }
    std::cout << std::left << std::setw(10) << name << std::right << std::fixed
              << std::setprecision(1) << std::setw(12) << median(start_ms) << std::setprecision(4)
              << std::setw(12) << median(step_ms) << std::setw(14) << median(observe_ms)
              << std::setprecision(1) << std::setw(12) << vehicles << "\n";
  }
  return 0;
}

const CommandRegistration kRegistration("bench-world",
                                        "time the SUMO World port per step (libsumo vs libtraci)",
                                        run_bench_world);

}  // namespace
}  // namespace crossplan::app
