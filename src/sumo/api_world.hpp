#pragma once
// The World implementation shared by the libsumo (embedded) and libtraci (remote) ports. SUMO's
// C++ API is the same set of headers for both: libsumo.h gives namespace libsumo, libtraci.h
// (which defines LIBTRACI first) gives namespace libtraci, so each port is a separate source file
// that includes its SUMO header and then this one, with an Api struct naming the namespace's
// classes:
//   struct Api { using Simulation = ...; using Vehicle = ...; using Junction = ...;
//                using Polygon = ...; using POI = ...; using GUI = ...;
//                static constexpr bool kRemote = ...; static constexpr const char* kName; };
// Embedded (kRemote = false): Simulation::load in this process, plain getters (function calls).
// Remote (kRemote = true): starts a SUMO binary and connects to it under its own label; every
// step one context subscription around a junction with an unbounded radius returns all vehicles
// (a getter is a TCP round trip). Private to src/sumo.

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "crossplan/core/error.hpp"
#include "crossplan/sumo/frames.hpp"
#include "crossplan/sumo/world.hpp"
#include "output_capture.hpp"
#include "sigpipe_guard.hpp"

namespace crossplan::sumo::detail {

inline std::string format_number(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// SUMO options crossplan always sets (DESIGN.md § SUMO facts). extra_args must not repeat them:
// SUMO rejects an option given twice.
inline std::vector<std::string> crossplan_sumo_args(const WorldOptions& options) {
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
  if (!options.error_log.empty()) {
    args.insert(args.end(), {"--error-log", options.error_log.string()});
  }
  args.insert(args.end(), options.extra_args.begin(), options.extra_args.end());
  return args;
}

inline void validate_options(const WorldOptions& options) {
  if (options.sumocfg.empty() && !options.attach) {
    throw core::Error("sumo: WorldOptions.sumocfg is empty");
  }
  // SUMO counts time in milliseconds.
  const double step_ms = options.step_length_s * 1000.0;
  if (!std::isfinite(step_ms) || step_ms < 1.0 - 1e-9 ||
      std::abs(step_ms - std::round(step_ms)) > 1e-6) {
    throw core::Error("sumo: step length " + format_number(options.step_length_s) +
                      " s must be a positive multiple of 0.001 s");
  }
  if (options.seed > kMaxSeed) {
    throw core::Error("sumo: seed " + std::to_string(options.seed) +
                      " is out of SUMO's range [0, 2147483647]");
  }
  if (options.sumo_binary.empty() && !options.attach) {
    throw core::Error("sumo: WorldOptions.sumo_binary is empty");
  }
}

// libtraci's console chatter while it waits for SUMO ("Could not connect to TraCI server at ...",
// " Retrying in 1 second") removed from captured output, keeping what SUMO (or the shell that
// started it) printed.
inline std::string without_connection_retries(const std::string& text) {
  std::string kept;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) {
      end = text.size();
    }
    const std::string line = text.substr(begin, end - begin);
    if (line.rfind("Could not connect to TraCI server", 0) != 0 &&
        line.rfind(" Retrying in", 0) != 0 && !line.empty()) {
      kept += (kept.empty() ? "" : "\n") + line;
    }
    begin = end + 1;
  }
  return kept;
}

// Which embedded World holds libsumo's one simulation (nullptr: none).
inline std::atomic<const void*>& libsumo_owner() {
  static std::atomic<const void*> owner{nullptr};
  return owner;
}

template <class Api>
class ApiWorld final : public World {
  using Simulation = typename Api::Simulation;
  using Vehicle = typename Api::Vehicle;
  using Junction = typename Api::Junction;
  static constexpr bool kRemote = Api::kRemote;
  // libtraci: connection attempts, one second apart (the first usually fails while SUMO starts).
  static constexpr int kConnectRetries = 10;

 public:
  ApiWorld() = default;
  ApiWorld(const ApiWorld&) = delete;
  ApiWorld& operator=(const ApiWorld&) = delete;
  ~ApiWorld() override {
    try {
      close();
    } catch (...) {  // NOLINT(bugprone-empty-catch): nothing sensible to do in a destructor
    }
  }

  void start(const WorldOptions& options) override {
    close();
    validate_options(options);
    if constexpr (!kRemote) {
      if (options.attach) {
        throw core::Error(
            "sumo: the embedded libsumo World cannot attach to a running SUMO (use "
            "the libtraci World)");
      }
      const void* expected = nullptr;
      if (!libsumo_owner().compare_exchange_strong(expected, this)) {
        throw core::Error(
            "sumo: libsumo runs one simulation per process and another World is running; close "
            "it first (or use separate processes, or the libtraci World)");
      }
      owns_libsumo_ = true;
    }
    static std::atomic<unsigned> connections{0};
    label_ =
        std::string("crossplan-") + Api::kName + "-" + std::to_string(connections.fetch_add(1));
    lost_ = false;
    attached_ = options.attach.has_value();
    if (attached_) {
      attach(*options.attach);
    } else {
      launch(options);
    }
    running_ = true;
    try {
      call("start", [&] {
        step_length_s_ = Simulation::getDeltaT();
        time_s_ = Simulation::getTime();
        if (attached_ && std::abs(step_length_s_ - options.step_length_s) > 1e-9) {
          throw core::Error("the SUMO at " + address(*options.attach) + " steps " +
                            format_number(step_length_s_) + " s, this run needs " +
                            format_number(options.step_length_s) +
                            " s (start SUMO with --step-length " +
                            format_number(options.step_length_s) +
                            ", or --set run.sumo_step_s=" + format_number(step_length_s_) + ")");
        }
        if constexpr (kRemote) {
          // A SUMO we start is sumo-gui by its name. Asking a headless SUMO (hasGUI: a GUI
          // command) makes it print "Error: ... GUI is not running" on its stderr, so only an
          // attached SUMO is asked.
          has_gui_ = attached_ ? Simulation::hasGUI()
                               : std::filesystem::path(options.sumo_binary)
                                         .filename()
                                         .string()
                                         .find("sumo-gui") != std::string::npos;
          const std::vector<std::string> junctions = Junction::getIDList();
          if (junctions.empty()) {
            throw core::Error("the net has no junction");
          }
          context_junction_ = junctions.front();
          Junction::subscribeContext(context_junction_, libsumo::CMD_GET_VEHICLE_VARIABLE, 1e9,
                                     kSnapshotVariables);
        }
        refresh();
      });
    } catch (...) {
      abandon();
      throw;
    }
  }

  void step() override {
    require_running("step");
    call("step", [&] {
      activate();
      Simulation::step();
      time_s_ = Simulation::getTime();
      collisions_.clear();
      if constexpr (kRemote) {
        // libtraci 1.15 does not implement getCollisions (SUMO #12861). SUMO's colliding-vehicles
        // list names, for each collision that started in this step, the victim, then the
        // collider (MSLane::handleCollisionBetween informs the listeners in that order).
        const std::vector<std::string> ids = Simulation::getCollidingVehiclesIDList();
        for (std::size_t i = 0; i + 1 < ids.size(); i += 2) {
          collisions_.push_back(CollisionReport{ids[i + 1], ids[i], "unknown", time_s_});
        }
      } else {
        for (const auto& c : Simulation::getCollisions()) {
          collisions_.push_back(CollisionReport{c.collider, c.victim, c.type, time_s_});
        }
      }
      teleported_ = Simulation::getStartingTeleportIDList();
      arrived_ = Simulation::getArrivedIDList();
      departed_ = Simulation::getDepartedIDList();
      refresh();
    });
  }

  double time_s() const override { return time_s_; }
  double step_length_s() const override { return step_length_s_; }

  std::vector<VehicleSnapshot> vehicles() const override {
    require_running("vehicles");
    std::vector<VehicleSnapshot> result;
    result.reserve(ids_.size());
    for (const auto& id : ids_) {
      if (view_radius_m_ && !in_view(id)) {
        continue;
      }
      result.push_back(snapshot(id));
    }
    return result;
  }

  void set_view(core::Vec2 centre_m, double radius_m) override {
    if (!std::isfinite(radius_m) || radius_m < 0.0 || !centre_m.allFinite()) {
      throw core::Error("sumo: set_view: radius " + format_number(radius_m) +
                        " m must be finite and >= 0, the centre finite");
    }
    view_centre_m_ = centre_m;
    view_radius_m_ = radius_m;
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
  std::vector<std::string> departed() const override { return departed_; }

  std::optional<double> end_time_s() const override {
    require_running("end_time_s");
    const double end = call("end_time_s", [&] {
      activate();
      return Simulation::getEndTime();
    });
    return end < 0.0 ? std::nullopt : std::optional<double>(end);
  }

  int expected_vehicles() const override {
    require_running("expected_vehicles");
    return call("expected_vehicles", [&] {
      activate();
      return Simulation::getMinExpectedNumber();
    });
  }

  std::vector<std::string> waiting_to_depart() const override {
    require_running("waiting_to_depart");
    return call("waiting_to_depart", [&] {
      activate();
      return Simulation::getPendingVehicles();
    });
  }

  std::optional<double> driving_distance_m(const std::string& id, const std::string& edge,
                                           double pos_m) const override {
    require_vehicle("driving_distance_m", id);
    const double d = call("driving_distance_m", [&] {
      activate();
      return Vehicle::getDrivingDistance(id, edge, pos_m);
    });
    // SUMO answers INVALID_DOUBLE_VALUE (a large negative number) when the place is not ahead.
    return d < -1e6 ? std::nullopt : std::optional<double>(d);
  }

  std::vector<std::string> route_edges(const std::string& id) const override {
    require_vehicle("route_edges", id);
    return call("route_edges", [&] {
      activate();
      return Vehicle::getRoute(id);
    });
  }

  void take_control(const std::string& id, LaneChanges lanes, SpeedChecks checks) override {
    require_vehicle("take_control", id);
    call("take_control", [&] {
      activate();
      if (sumo_modes_.count(id) == 0) {
        sumo_modes_[id] = {Vehicle::getSpeedMode(id), Vehicle::getLaneChangeMode(id)};
      }
      Vehicle::setSpeedMode(id, checks == SpeedChecks::kSumo ? 31 : 32);
      Vehicle::setLaneChangeMode(id, lanes == LaneChanges::kStrategic ? 513 : 0);
    });
  }

  void release_control(const std::string& id) override {
    require_vehicle("release_control", id);
    const auto it = sumo_modes_.find(id);
    if (it == sumo_modes_.end()) {
      throw core::Error("sumo: release_control: vehicle '" + id + "' is not under control");
    }
    call("release_control", [&] {
      activate();
      Vehicle::setSpeed(id, -1.0);
      Vehicle::setSpeedMode(id, it->second.first);
      Vehicle::setLaneChangeMode(id, it->second.second);
    });
    sumo_modes_.erase(it);
  }

  void set_speed(const std::string& id, double speed_mps) override {
    require_vehicle("set_speed", id);
    if (!std::isfinite(speed_mps) || speed_mps < 0.0) {
      throw core::Error("sumo: set_speed: speed " + format_number(speed_mps) + " m/s for '" + id +
                        "' must be finite and >= 0");
    }
    call("set_speed", [&] {
      activate();
      Vehicle::setSpeed(id, speed_mps);
    });
  }

  void place(const std::string& id, core::Vec2 centre_m, double heading_rad, double speed_mps,
             const std::string& lane_id) override {
    require_vehicle("place", id);
    if (!centre_m.allFinite() || !std::isfinite(heading_rad) || !std::isfinite(speed_mps) ||
        speed_mps < 0.0) {
      throw core::Error("sumo: place: pose of '" + id + "' must be finite, its speed >= 0");
    }
    call("place '" + id + "'", [&] {
      activate();
      if (sumo_modes_.count(id) == 0) {
        sumo_modes_[id] = {Vehicle::getSpeedMode(id), Vehicle::getLaneChangeMode(id)};
        Vehicle::setSpeedMode(id, 32);
        Vehicle::setLaneChangeMode(id, 0);
      }
      const double length = Vehicle::getLength(id);
      const core::Vec2 front = front_from_centre(centre_m, heading_rad, length);
      Vehicle::setSpeed(id, speed_mps);
      // The recorded lane as the hint ("edge_index"; internal lanes ":J_k_i" too), so that SUMO
      // does not match the pose onto a crossing lane of a junction.
      const std::size_t sep = lane_id.rfind('_');
      const bool hint = sep != std::string::npos && sep + 1 < lane_id.size();
      Vehicle::moveToXY(id, hint ? lane_id.substr(0, sep) : "",
                        hint ? std::stoi(lane_id.substr(sep + 1)) : -1, front.x(), front.y(),
                        sumo_angle_from_heading(heading_rad), 2);  // exact
    });
  }

  void remove(const std::string& id) override {
    require_vehicle("remove", id);
    call("remove '" + id + "'", [&] {
      activate();
      Vehicle::remove(id);
    });
    sumo_modes_.erase(id);
  }

  double acceleration_mps2(const std::string& id) const override {
    require_vehicle("acceleration_mps2", id);
    if constexpr (kRemote) {
      return remote_.at(id).acceleration_mps2;
    } else {
      return call("acceleration_mps2", [&] { return Vehicle::getAcceleration(id); });
    }
  }

  std::optional<LaneLeader> lane_leader(const std::string& id, double lookahead_m) const override {
    require_vehicle("lane_leader", id);
    return call("lane_leader", [&]() -> std::optional<LaneLeader> {
      const std::pair<std::string, double> leader = Vehicle::getLeader(id, lookahead_m);
      if (leader.first.empty()) {
        return std::nullopt;
      }
      return LaneLeader{leader.first, leader.second + Vehicle::getMinGap(id)};
    });
  }

  bool can_draw() const override { return kRemote && running_ && !lost_ && has_gui_; }

  void draw_polyline(const std::string& id, const std::vector<core::Vec2>& points_m, Rgba colour,
                     double width_m, int layer) override {
    if (!can_draw()) {
      return;
    }
    if (points_m.size() < 2) {
      throw core::Error("sumo: draw_polyline '" + id + "': needs at least 2 points");
    }
    libsumo::TraCIPositionVector shape;
    for (const auto& p : points_m) {
      libsumo::TraCIPosition point;
      point.x = p.x();
      point.y = p.y();
      shape.value.push_back(point);
    }
    const libsumo::TraCIColor c(colour.r, colour.g, colour.b, colour.a);
    call("draw_polyline '" + id + "'", [&] {
      activate();
      remove_drawing(id);  // replace: its shape, colour and width may all change
      Api::Polygon::add(id, shape, c, false, "crossplan", layer, width_m);
    });
    drawings_[id] = Drawn::kPolyline;
  }

  void draw_point(const std::string& id, core::Vec2 point_m, Rgba colour, double diameter_m,
                  int layer) override {
    if (!can_draw()) {
      return;
    }
    const libsumo::TraCIColor c(colour.r, colour.g, colour.b, colour.a);
    call("draw_point '" + id + "'", [&] {
      activate();
      remove_drawing(id);
      Api::POI::add(id, point_m.x(), point_m.y(), c, "crossplan", layer, "", diameter_m,
                    diameter_m);
    });
    drawings_[id] = Drawn::kPoint;
  }

  void erase_drawing(const std::string& id) override {
    if (!can_draw() || drawings_.count(id) == 0) {
      return;
    }
    call("erase_drawing '" + id + "'", [&] {
      activate();
      remove_drawing(id);
    });
    drawings_.erase(id);
  }

  void erase_drawings() override {
    if (!can_draw()) {
      drawings_.clear();
      return;
    }
    call("erase_drawings", [&] {
      activate();
      for (const auto& [id, kind] : drawings_) {
        remove_drawing(id);
      }
    });
    drawings_.clear();
  }

  void show_area(core::Vec2 min_m, core::Vec2 max_m) override {
    if (can_draw()) {
      call("show_area", [&] {
        activate();
        Api::GUI::setBoundary(kView, min_m.x(), min_m.y(), max_m.x(), max_m.y());
      });
    }
  }

  void screenshot(const std::filesystem::path& png) override {
    if (can_draw()) {
      call("screenshot '" + png.string() + "'", [&] {
        activate();
        Api::GUI::screenshot(kView, png.string());
      });
    }
  }

  void close() override {
    erase_drawings();  // a sumo-gui window may stay open after the run; leave it clean
    const bool was_running = running_ && !lost_;
    running_ = false;
    ids_.clear();
    id_set_.clear();
    remote_.clear();
    collisions_.clear();
    teleported_.clear();
    arrived_.clear();
    departed_.clear();
    sumo_modes_.clear();
    view_radius_m_.reset();
    if (was_running) {
      try {
        call("close", [&] {
          activate();
          if constexpr (kRemote) {
            connected_ = false;
            Simulation::close();
          } else if (Simulation::isLoaded()) {
            Simulation::close();
          }
        });
      } catch (...) {
        abandon();
        throw;
      }
    }
    abandon();
  }

 private:
  // Loads the configuration (libsumo) or starts the SUMO binary and connects (libtraci); a
  // failure throws core::Error with SUMO's message.
  void launch(const WorldOptions& options) {
    const std::vector<std::string> args = crossplan_sumo_args(options);
    const SigpipeGuard sigpipe(kRemote);
    OutputCapture sumo_stderr(2);  // SUMO prints its load errors there
    OutputCapture sumo_stdout(1);  // libtraci prints its connection retries there
    try {
      if constexpr (kRemote) {
        std::vector<std::string> command = {options.sumo_binary};
        command.insert(command.end(), args.begin(), args.end());
        Simulation::start(command, -1, kConnectRetries, label_);
        connected_ = true;
      } else {
        if (Simulation::isLoaded()) {
          Simulation::close();  // someone used libsumo directly; we own it now
        }
        Simulation::load(args);
      }
      sumo_stdout.finish();
      sumo_stderr.finish();
    } catch (const std::exception& e) {
      std::string message = e.what();
      if constexpr (kRemote) {
        // A sumo child that fails to load may drop the TraCI connection before it prints why:
        // give it a moment (bounded) to write its message.
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
        while (sumo_stderr.peek().empty() && std::chrono::steady_clock::now() < deadline) {
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
      }
      std::string printed = without_connection_retries(sumo_stdout.finish());
      const std::string printed_stderr = sumo_stderr.finish();
      printed += (printed.empty() || printed_stderr.empty() ? "" : "\n") + printed_stderr;
      if (!printed.empty() && printed.find(message) == std::string::npos) {
        message = message == "Process Error" ? printed : message + "\n" + printed;
      }
      abandon();
      throw core::Error("sumo: cannot load '" + options.sumocfg.string() + "': " + message);
    }
  }

  // Removes our drawing `id` from SUMO if it is there (a polygon or a POI); the caller updates
  // drawings_.
  void remove_drawing(const std::string& id) const {
    const auto it = drawings_.find(id);
    if (it == drawings_.end()) {
      return;
    }
    if (it->second == Drawn::kPolyline) {
      Api::Polygon::remove(id);
    } else {
      Api::POI::remove(id);
    }
  }

  static std::string address(const TraciAttach& a) { return a.host + ":" + std::to_string(a.port); }

  // libtraci: connects to a running SUMO (retrying once a second for timeout_s) and sets the
  // client order; throws core::Error naming host:port when it cannot be reached.
  void attach(const TraciAttach& a) {
    if constexpr (kRemote) {
      if (a.port < 1 || a.port > 65535 || !std::isfinite(a.timeout_s) || a.timeout_s < 0.0) {
        throw core::Error("sumo: attach: port " + std::to_string(a.port) +
                          " must be in 1..65535 and the timeout " + format_number(a.timeout_s) +
                          " s >= 0");
      }
      const SigpipeGuard sigpipe(true);
      OutputCapture retries(1);  // libtraci prints each failed attempt on stdout
      try {
        Simulation::init(a.port, static_cast<int>(std::ceil(a.timeout_s)), a.host, label_);
        connected_ = true;
        Simulation::setOrder(a.client_order);
        retries.finish();
      } catch (const std::exception& e) {
        retries.finish();
        const bool reached = connected_;
        abandon();
        if (reached) {
          throw core::Error("sumo: the SUMO at " + address(a) + " refused client order " +
                            std::to_string(a.client_order) + ": " + e.what());
        }
        throw core::Error("sumo: cannot reach SUMO at " + address(a) + " within " +
                          format_number(a.timeout_s) + " s; is it running with --remote-port " +
                          std::to_string(a.port) + " (and --num-clients for every client)? (" +
                          e.what() + ")");
      }
    } else {
      (void)a;
    }
  }

  struct RemoteVehicle {
    VehicleSnapshot snapshot;
    double acceleration_mps2 = 0.0;
  };

  static constexpr const char* kView = "View #0";  // sumo-gui's first (main) view

  inline static const std::vector<int> kSnapshotVariables = {
      libsumo::VAR_POSITION,     libsumo::VAR_ANGLE,       libsumo::VAR_SPEED,
      libsumo::VAR_LENGTH,       libsumo::VAR_WIDTH,       libsumo::VAR_LANE_ID,
      libsumo::VAR_ACCELERATION, libsumo::VAR_DECEL,       libsumo::VAR_EMERGENCY_DECEL,
      libsumo::VAR_TAU,          libsumo::VAR_VEHICLECLASS};

  // A SUMO API call; libtraci calls run with SIGPIPE ignored. SUMO's exceptions become
  // core::Error("sumo: <what>: <SUMO's message>"); with libtraci, anything but a TraCIException
  // (a FatalTraCIError, a socket error) means the connection is gone: ConnectionLost, and every
  // later call throws it too.
  template <class F>
  auto call(const std::string& what, F&& f) const -> decltype(f()) {
    [[maybe_unused]] const SigpipeGuard guard(kRemote);
    try {
      return f();
    } catch (const core::Error&) {
      throw;
    } catch (const libsumo::TraCIException& e) {
      throw core::Error("sumo: " + what + ": " + e.what());
    } catch (const std::exception& e) {
      if constexpr (kRemote) {
        lost_ = true;
        throw ConnectionLost("sumo: " + what + ": SUMO closed the connection at t = " +
                             format_number(time_s_) + " s (" + e.what() + ")");
      }
      throw core::Error("sumo: " + what + ": " + e.what());
    }
  }

  void require_running(const char* what) const {
    if (lost_) {
      throw ConnectionLost(std::string("sumo: ") + what +
                           ": SUMO closed the connection at t = " + format_number(time_s_) + " s");
    }
    if (!running_) {
      throw core::Error(std::string("sumo: ") + what + ": no simulation is running (call start)");
    }
  }

  void require_vehicle(const char* what, const std::string& id) const {
    require_running(what);
    if (id_set_.count(id) == 0) {
      throw core::Error(std::string("sumo: ") + what + ": vehicle '" + id +
                        "' is not in the simulation");
    }
  }

  // libtraci: make this World's connection the current one (several may be open).
  void activate() const {
    if constexpr (kRemote) {
      if (connected_) {
        Simulation::switchConnection(label_);
      }
    }
  }

  // Forgets the simulation after a failure or close; frees libsumo for other Worlds.
  void abandon() {
    running_ = false;
    if constexpr (kRemote) {
      if (connected_) {
        connected_ = false;
        try {
          const SigpipeGuard guard(true);
          Simulation::switchConnection(label_);
          Simulation::close();
        } catch (...) {  // NOLINT(bugprone-empty-catch): the connection is gone either way
        }
      }
    } else {
      if (Simulation::isLoaded()) {
        try {
          Simulation::close();  // e.g. a route error leaves a half-loaded simulation
        } catch (...) {         // NOLINT(bugprone-empty-catch): nothing left to release
        }
      }
      if (owns_libsumo_) {
        owns_libsumo_ = false;
        libsumo_owner().store(nullptr);
      }
    }
  }

  // Vehicles present after the last step, sorted by id.
  void refresh() {
    if constexpr (kRemote) {
      remote_.clear();
      ids_.clear();
      const auto results = Junction::getContextSubscriptionResults(context_junction_);
      for (const auto& [id, values] : results) {
        remote_.emplace(id, remote_vehicle(id, values));
        ids_.push_back(id);
      }
    } else {
      ids_ = Vehicle::getIDList();
    }
    std::sort(ids_.begin(), ids_.end());
    id_set_ = std::unordered_set<std::string>(ids_.begin(), ids_.end());
  }

  static VehicleSnapshot make_snapshot(const std::string& id, double front_x, double front_y,
                                       double angle_deg, double speed_mps, double length_m,
                                       double width_m, std::string lane_id) {
    VehicleSnapshot s;
    s.id = id;
    s.heading_rad = heading_from_sumo_angle(angle_deg);
    s.length_m = length_m;
    s.width_m = width_m;
    s.centre_m = centre_from_front(core::Vec2(front_x, front_y), s.heading_rad, length_m);
    s.speed_mps = speed_mps;
    s.lane_id = std::move(lane_id);
    return s;
  }

  static RemoteVehicle remote_vehicle(const std::string& id, const libsumo::TraCIResults& values) {
    auto get = [&](int variable) -> const libsumo::TraCIResult& {
      const auto it = values.find(variable);
      CROSSPLAN_ASSERT(it != values.end() && it->second, "subscription result missing");
      return *it->second;
    };
    auto number = [&](int variable) {
      const auto* d = dynamic_cast<const libsumo::TraCIDouble*>(&get(variable));
      CROSSPLAN_ASSERT(d != nullptr, "subscription result is not a double");
      return d->value;
    };
    const auto* front = dynamic_cast<const libsumo::TraCIPosition*>(&get(libsumo::VAR_POSITION));
    const auto* lane = dynamic_cast<const libsumo::TraCIString*>(&get(libsumo::VAR_LANE_ID));
    const auto* vclass = dynamic_cast<const libsumo::TraCIString*>(&get(libsumo::VAR_VEHICLECLASS));
    CROSSPLAN_ASSERT(front != nullptr && lane != nullptr && vclass != nullptr,
                     "subscription result of a wrong type");
    RemoteVehicle v;
    v.snapshot = make_snapshot(id, front->x, front->y, number(libsumo::VAR_ANGLE),
                               number(libsumo::VAR_SPEED), number(libsumo::VAR_LENGTH),
                               number(libsumo::VAR_WIDTH), lane->value);
    v.acceleration_mps2 = number(libsumo::VAR_ACCELERATION);
    v.snapshot.decel_mps2 = number(libsumo::VAR_DECEL);
    v.snapshot.emergency_decel_mps2 = number(libsumo::VAR_EMERGENCY_DECEL);
    v.snapshot.tau_s = number(libsumo::VAR_TAU);
    v.snapshot.vclass = vclass->value;
    return v;
  }

  // Whether the vehicle's centre is within the view (the centre from its front bumper).
  bool in_view(const std::string& id) const {
    if constexpr (kRemote) {
      return (remote_.at(id).snapshot.centre_m - view_centre_m_).norm() <= *view_radius_m_;
    } else {
      return call("vehicle '" + id + "'", [&] {
        const libsumo::TraCIPosition front = Vehicle::getPosition(id);
        // The centre is within half a length of the front: test the front against a radius
        // enlarged by the vehicle's length, then the exact centre.
        const core::Vec2 f(front.x, front.y);
        const double length = Vehicle::getLength(id);
        if ((f - view_centre_m_).norm() > *view_radius_m_ + length) {
          return false;
        }
        return (snapshot(id).centre_m - view_centre_m_).norm() <= *view_radius_m_;
      });
    }
  }

  VehicleSnapshot snapshot(const std::string& id) const {
    if constexpr (kRemote) {
      return remote_.at(id).snapshot;
    } else {
      return call("vehicle '" + id + "'", [&] {
        const libsumo::TraCIPosition front = Vehicle::getPosition(id);
        VehicleSnapshot s =
            make_snapshot(id, front.x, front.y, Vehicle::getAngle(id), Vehicle::getSpeed(id),
                          Vehicle::getLength(id), Vehicle::getWidth(id), Vehicle::getLaneID(id));
        s.decel_mps2 = Vehicle::getDecel(id);
        s.emergency_decel_mps2 = Vehicle::getEmergencyDecel(id);
        s.tau_s = Vehicle::getTau(id);
        s.vclass = Vehicle::getVehicleClass(id);
        return s;
      });
    }
  }

  std::string label_;  // libtraci connection label
  bool running_ = false;
  mutable bool lost_ = false;  // libtraci: SUMO closed the connection (see call)
  bool attached_ = false;      // libtraci: connected to someone else's SUMO (TraciAttach)
  bool has_gui_ = false;       // libtraci: the SUMO is sumo-gui
  enum class Drawn { kPolyline, kPoint };
  std::unordered_map<std::string, Drawn> drawings_;  // what we drew in SUMO, by id
  bool connected_ = false;                           // libtraci: a connection under label_ is open
  bool owns_libsumo_ = false;     // libsumo: this World holds the process's simulation
  std::string context_junction_;  // libtraci: centre of the all-vehicles subscription
  double step_length_s_ = 0.0;
  double time_s_ = 0.0;
  std::vector<std::string> ids_;  // vehicles after the last step, sorted
  std::unordered_set<std::string> id_set_;
  std::unordered_map<std::string, RemoteVehicle> remote_;  // libtraci: values of the last step
  std::vector<CollisionReport> collisions_;
  std::vector<std::string> teleported_;
  std::vector<std::string> arrived_;
  std::vector<std::string> departed_;
  std::unordered_map<std::string, std::pair<int, int>> sumo_modes_;  // id -> (speed, lane-change)
  core::Vec2 view_centre_m_ = core::Vec2::Zero();
  std::optional<double> view_radius_m_;  // nullopt: every vehicle is in view
};

}  // namespace crossplan::sumo::detail
