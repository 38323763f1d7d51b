// World on embedded libsumo (DESIGN.md § SUMO facts; SUMO notes §1, §3, §4). libsumo is a
// process-wide singleton: one LibsumoWorld at a time may hold a running simulation.

#include <libsumo/libsumo.h>

#include <atomic>
#include <charconv>
#include <cmath>
#include <unordered_set>

#include "crossplan/core/error.hpp"
#include "crossplan/sumo/frames.hpp"
#include "crossplan/sumo/world.hpp"
#include "stderr_capture.hpp"

namespace crossplan::sumo {
namespace {

// Which World holds libsumo's one simulation (nullptr: none).
std::atomic<const void*>& libsumo_owner() {
  static std::atomic<const void*> owner{nullptr};
  return owner;
}

std::string format_number(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// Runs a libsumo call; SUMO's exceptions become core::Error("sumo: <what>: <SUMO's message>").
template <class F>
auto translated(const std::string& what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const libsumo::TraCIException& e) {
    throw core::Error("sumo: " + what + ": " + e.what());
  } catch (const libsumo::FatalTraCIError& e) {
    throw core::Error("sumo: " + what + ": " + e.what());
  }
}

class LibsumoWorld final : public World {
 public:
  LibsumoWorld() = default;
  LibsumoWorld(const LibsumoWorld&) = delete;
  LibsumoWorld& operator=(const LibsumoWorld&) = delete;
  ~LibsumoWorld() override {
    try {
      close();
    } catch (...) {  // NOLINT(bugprone-empty-catch): nothing sensible to do in a destructor
    }
  }

  void start(const WorldOptions& options) override {
    close();
    validate(options);
    const void* expected = nullptr;
    if (!libsumo_owner().compare_exchange_strong(expected, this)) {
      throw core::Error(
          "sumo: libsumo runs one simulation per process and another World is running; close "
          "it first (or use separate processes)");
    }
    owns_libsumo_ = true;
    std::vector<std::string> args = {"-c",
                                     options.sumocfg.string(),
                                     "--step-length",
                                     format_number(options.step_length_s),
                                     "--seed",
                                     std::to_string(options.seed),
                                     "--collision.check-junctions",
                                     "true",
                                     "--collision.mingap-factor",
                                     "0",
                                     "--collision.action",
                                     "warn",
                                     "--time-to-teleport",
                                     "-1",
                                     "--step-method.ballistic",
                                     "true",
                                     "--no-step-log",
                                     "true",
                                     "--no-warnings",
                                     "true"};
    args.insert(args.end(), options.extra_args.begin(), options.extra_args.end());
    detail::StderrCapture sumo_stderr;  // SUMO prints its load errors there
    try {
      if (libsumo::Simulation::isLoaded()) {
        libsumo::Simulation::close();  // someone used libsumo directly; we own it now
      }
      libsumo::Simulation::load(args);
      sumo_stderr.finish();
    } catch (const std::exception& e) {
      std::string message = e.what();
      const std::string printed = sumo_stderr.finish();
      if (!printed.empty() && printed.find(message) == std::string::npos) {
        message = message == "Process Error" ? printed : message + "\n" + printed;
      }
      if (libsumo::Simulation::isLoaded()) {
        libsumo::Simulation::close();  // a route error leaves a half-loaded simulation
      }
      release();
      throw core::Error("sumo: cannot load '" + options.sumocfg.string() + "': " + message);
    }
    running_ = true;
    step_length_s_ = libsumo::Simulation::getDeltaT();
    time_s_ = libsumo::Simulation::getTime();
    refresh_ids();
  }

  void step() override {
    require_running("step");
    translated("step", [] { libsumo::Simulation::step(); });
    time_s_ = libsumo::Simulation::getTime();
    collisions_.clear();
    for (const auto& c : libsumo::Simulation::getCollisions()) {
      collisions_.push_back(CollisionReport{c.collider, c.victim, c.type, time_s_});
    }
    teleported_ = libsumo::Simulation::getStartingTeleportIDList();
    arrived_ = libsumo::Simulation::getArrivedIDList();
    refresh_ids();
  }

  double time_s() const override { return time_s_; }
  double step_length_s() const override { return step_length_s_; }

  std::vector<VehicleSnapshot> vehicles() const override {
    require_running("vehicles");
    std::vector<VehicleSnapshot> result;
    result.reserve(ids_.size());
    for (const auto& id : ids_) {
      result.push_back(snapshot(id));
    }
    return result;
  }

  std::optional<VehicleSnapshot> vehicle(const std::string& id) const override {
    require_running("vehicle");
    if (id_set_.count(id) == 0) {
      return std::nullopt;
    }
    return snapshot(id);
  }

  std::vector<CollisionReport> collisions() const override { return collisions_; }
  std::vector<std::string> teleported() const override { return teleported_; }
  std::vector<std::string> arrived() const override { return arrived_; }

  std::vector<std::string> route_edges(const std::string& id) const override {
    require_running("route_edges");
    return translated("route_edges", [&] { return libsumo::Vehicle::getRoute(id); });
  }

  void take_control(const std::string& id) override {
    require_running("take_control");
    translated("take_control", [&] {
      libsumo::Vehicle::setSpeedMode(id, 32);
      libsumo::Vehicle::setLaneChangeMode(id, 0);
    });
  }

  void set_speed(const std::string& id, double speed_mps) override {
    require_running("set_speed");
    if (!std::isfinite(speed_mps) || speed_mps < 0.0) {
      throw core::Error("sumo: set_speed: speed " + format_number(speed_mps) + " m/s for '" + id +
                        "' must be finite and >= 0");
    }
    translated("set_speed", [&] { libsumo::Vehicle::setSpeed(id, speed_mps); });
  }

  double acceleration_mps2(const std::string& id) const override {
    require_running("acceleration_mps2");
    return translated("acceleration_mps2", [&] { return libsumo::Vehicle::getAcceleration(id); });
  }

  void close() override {
    const bool was_running = running_;
    running_ = false;
    ids_.clear();
    id_set_.clear();
    collisions_.clear();
    teleported_.clear();
    arrived_.clear();
    if (was_running) {
      translated("close", [] {
        if (libsumo::Simulation::isLoaded()) {
          libsumo::Simulation::close();
        }
      });
    }
    release();
  }

 private:
  static void validate(const WorldOptions& options) {
    if (options.sumocfg.empty()) {
      throw core::Error("sumo: WorldOptions.sumocfg is empty");
    }
    // SUMO counts time in milliseconds.
    const double step_ms = options.step_length_s * 1000.0;
    if (!std::isfinite(step_ms) || step_ms < 1.0 - 1e-9 ||
        std::abs(step_ms - std::round(step_ms)) > 1e-6) {
      throw core::Error("sumo: step length " + format_number(options.step_length_s) +
                        " s must be a positive multiple of 0.001 s");
    }
    if (options.seed > 2147483647ULL) {
      throw core::Error("sumo: seed " + std::to_string(options.seed) +
                        " is out of SUMO's range [0, 2147483647]");
    }
  }

  void require_running(const char* what) const {
    if (!running_) {
      throw core::Error(std::string("sumo: ") + what + ": no simulation is running (call start)");
    }
  }

  void release() {
    if (owns_libsumo_) {
      owns_libsumo_ = false;
      libsumo_owner().store(nullptr);
    }
  }

  void refresh_ids() {
    ids_ = libsumo::Vehicle::getIDList();
    id_set_ = std::unordered_set<std::string>(ids_.begin(), ids_.end());
  }

  static VehicleSnapshot snapshot(const std::string& id) {
    return translated("vehicle '" + id + "'", [&] {
      const libsumo::TraCIPosition front = libsumo::Vehicle::getPosition(id);
      VehicleSnapshot s;
      s.id = id;
      s.heading_rad = heading_from_sumo_angle(libsumo::Vehicle::getAngle(id));
      s.length_m = libsumo::Vehicle::getLength(id);
      s.width_m = libsumo::Vehicle::getWidth(id);
      s.centre_m = centre_from_front(core::Vec2(front.x, front.y), s.heading_rad, s.length_m);
      s.speed_mps = libsumo::Vehicle::getSpeed(id);
      s.lane_id = libsumo::Vehicle::getLaneID(id);
      return s;
    });
  }

  bool running_ = false;
  bool owns_libsumo_ = false;
  double step_length_s_ = 0.0;
  double time_s_ = 0.0;
  std::vector<std::string> ids_;  // vehicles in the net after the last step, SUMO's order
  std::unordered_set<std::string> id_set_;
  std::vector<CollisionReport> collisions_;
  std::vector<std::string> teleported_;
  std::vector<std::string> arrived_;
};

}  // namespace

std::unique_ptr<World> make_libsumo_world() {
  return std::make_unique<LibsumoWorld>();
}

}  // namespace crossplan::sumo
