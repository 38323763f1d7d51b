#pragma once
// The World port (DESIGN.md § Modules): the simulator as crossplan sees it. Value snapshots in
// crossplan's units and frames: SUMO net coordinates (m), centres (not SUMO's front bumper),
// mathematical headings (rad, CCW from +x; SUMO's navigation degrees are converted here), m/s.
// This is the only virtual boundary of crossplan. Implementations: make_libsumo_world() (embedded,
// default) and make_libtraci_world() (a sumo or sumo-gui process over TraCI).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "crossplan/core/error.hpp"
#include "crossplan/core/vec2.hpp"

namespace crossplan::sumo {

// One vehicle at the end of the last step.
struct VehicleSnapshot {
  std::string id;
  core::Vec2 centre_m = core::Vec2::Zero();  // world frame; centre of the box, NOT the front bumper
  double heading_rad = 0.0;                  // math: CCW from +x
  double speed_mps = 0.0;
  double length_m = 0.0;
  double width_m = 0.0;
  std::string lane_id;  // may be an internal lane (":J_k_0")
  // The vehicle's vType limits (m/s², > 0): decel is its comfortable maximum deceleration
  // (braking harder is SUMO's "emergency braking"), emergency_decel its physical maximum.
  double decel_mps2 = 0.0;
  double emergency_decel_mps2 = 0.0;
  // Its vType's tau (s): the driver's desired time headway in every SUMO car-following model
  // (Krauss, IDM, ...); 0 = unknown.
  double tau_s = 0.0;
  std::string vclass;  // its vType's vClass ("passenger", "bus", ...); "" = unknown
};

// A collision SUMO registered during the last step (--collision.action warn: the embedded World
// reports it every step while the shapes overlap; the libtraci World once, see below).
struct CollisionReport {
  std::string collider;
  std::string victim;
  std::string type;     // SUMO's type: "collision" (same lane), "junction", "frontal", ...
  double time_s = 0.0;  // simulation time after the step in which it was registered
};

// The vehicle another one follows on its lanes in SUMO, and the bumper-to-bumper gap between them
// along those lanes (m; SUMO's leader distance plus the follower's minGap).
struct LaneLeader {
  std::string id;
  double gap_m = 0.0;
};

// SUMO's --seed is an int: the largest seed it takes.
inline constexpr std::uint64_t kMaxSeed = 2147483647;

// libtraci World only: attach to a SUMO that another program started with --remote-port PORT
// --num-clients n (n >= 2 when that program steps it too) instead of starting one. That SUMO runs
// with its own options: WorldOptions' sumocfg, seed, extra_args and sumo_binary are not used, and
// its step length must equal step_length_s.
struct TraciAttach {
  std::string host = "localhost";
  int port = 0;             // 1..65535
  int client_order = 1;     // SUMO's setOrder: each step the clients' commands run in this order
  double timeout_s = 10.0;  // how long to try to connect (libtraci retries once a second)
};

struct WorldOptions {
  std::filesystem::path sumocfg;  // the .sumocfg to load
  double step_length_s = 0.1;     // SUMO --step-length
  std::uint64_t seed = 0;         // SUMO --seed, at most kMaxSeed
  // Appended after crossplan's own SUMO options (which they must not repeat: SUMO rejects an
  // option given twice).
  std::vector<std::string> extra_args;
  // libtraci World only: the SUMO binary to start, e.g. "sumo-gui" (then add "--start" and
  // "--quit-on-end" to extra_args to run without clicking).
  std::string sumo_binary = "sumo";
  std::optional<TraciAttach> attach = std::nullopt;  // libtraci World only; see TraciAttach
  // When set, SUMO writes its warnings and errors to this file (--error-log) instead of none
  // (crossplan starts SUMO with --no-warnings). Not used when attaching (SUMO is someone else's).
  std::filesystem::path error_log = {};
};

// SUMO ended the connection (it quit, was killed, or another client closed it) while a libtraci
// World was running. The World is not running afterwards (close() is a no-op).
class ConnectionLost : public core::Error {
 public:
  explicit ConnectionLost(const std::string& message) : core::Error(message) {}
};

// An RGBA colour for World drawings (0..255 each).
struct Rgba {
  unsigned char r = 0, g = 0, b = 0, a = 255;
};

class World {
 public:
  virtual ~World();

  // Loads the configuration with crossplan's options (step length, seed, junction collision
  // check with mingap factor 0 and action warn, no teleports, ballistic update). Throws
  // core::Error carrying SUMO's message when SUMO cannot load it. A running simulation is closed
  // first. After start, time_s() is the begin time and no step has been made.
  virtual void start(const WorldOptions& options) = 0;
  // One SUMO step of step_length_s().
  virtual void step() = 0;
  virtual double time_s() const = 0;
  virtual double step_length_s() const = 0;

  // Every vehicle in the net (including those on internal lanes), sorted by id.
  virtual std::vector<VehicleSnapshot> vehicles() const = 0;
  // The vehicle, or nullopt when it is not (or no longer) in the net.
  virtual std::optional<VehicleSnapshot> vehicle(const std::string& id) const = 0;

  // Restricts vehicles() to the vehicles whose centre lies within radius_m of centre_m (the
  // vehicles near the planning area; a whole town has thousands). vehicle(id) and the per-vehicle
  // calls are not restricted. Until called (and after start), vehicles() returns every vehicle.
  virtual void set_view(core::Vec2 centre_m, double radius_m) = 0;

  // Events of the last step.
  virtual std::vector<CollisionReport> collisions() const = 0;
  virtual std::vector<std::string> teleported() const = 0;  // started teleporting
  virtual std::vector<std::string> arrived() const = 0;     // left the net (or were removed)
  virtual std::vector<std::string> departed() const = 0;    // entered the net

  // The configuration's end time (s; SUMO's --end), nullopt when it has none. SUMO does not stop
  // there by itself while a client steps it.
  virtual std::optional<double> end_time_s() const = 0;
  // Vehicles running or still to depart (SUMO's minimum expected number): 0 when no vehicle is
  // left in the scenario.
  virtual int expected_vehicles() const = 0;
  // Vehicles whose departure time has come but that SUMO could not insert yet (its insertion
  // queue: Simulation::getPendingVehicles).
  virtual std::vector<std::string> waiting_to_depart() const = 0;

  // The edges of the vehicle's route. The per-vehicle calls below throw core::Error naming
  // the id when that vehicle is not in the net (not departed yet, or gone).
  virtual std::vector<std::string> route_edges(const std::string& id) const = 0;
  // How far (m) the vehicle's front bumper still has to drive along its route to the position
  // pos_m on `edge` (its first occurrence ahead); nullopt when that position is not ahead of it
  // on its route.
  virtual std::optional<double> driving_distance_m(const std::string& id, const std::string& edge,
                                                   double pos_m) const = 0;
  // The vehicle `id` follows on its route's lanes within lookahead_m (SUMO's getLeader), nullopt
  // when there is none. The default (worlds without lanes, test doubles) knows none.
  virtual std::optional<LaneLeader> lane_leader(const std::string& /*id*/,
                                                double /*lookahead_m*/) const {
    return std::nullopt;
  }

  enum class LaneChanges {
    kNone,       // lane-change mode 0: the vehicle stays on its lane
    kStrategic,  // mode 513: only the changes its route needs, never into a conflict with others
  };
  enum class SpeedChecks {
    kNone,  // speed mode 32: SUMO checks nothing; set_speed is the speed driven
    // speed mode 31 (SUMO's default): SUMO keeps its safe speed behind a leader, its accel/decel
    // bounds, right of way and red lights; set_speed is then an upper bound
    kSumo,
  };
  // Hands the vehicle's longitudinal control to crossplan: speed mode per `checks`, lane changes
  // as given (strategic: SUMO still changes lanes to follow its route). Remembers SUMO's modes of
  // the vehicle for release_control; calling it again only changes the lanes and the checks.
  virtual void take_control(const std::string& id, LaneChanges lanes = LaneChanges::kNone,
                            SpeedChecks checks = SpeedChecks::kNone) = 0;
  // Gives the vehicle back to SUMO's driver: the speed and lane-change modes it had before
  // take_control, and setSpeed(-1) (SUMO's own speed choice again).
  virtual void release_control(const std::string& id) = 0;
  // The speed the vehicle drives in the next step (persists until changed); >= 0.
  virtual void set_speed(const std::string& id, double speed_mps) = 0;
  // SUMO's acceleration of the vehicle in the last step (m/s²).
  virtual double acceleration_mps2(const std::string& id) const = 0;

  // Replay (issue 9 § Traffic modes; SUMO notes §1f). Puts the vehicle exactly at the pose at
  // the end of the next step (moveToXY with keepRoute 2: exact; applied after SUMO's own
  // movement), its
  // speed set to speed_mps, on lane_id (SUMO's lane id the pose is on, as VehicleSnapshot has
  // it; "" = let SUMO match it). The first call takes its control like take_control (speed mode
  // 32, lane-change mode 0; release_control hands it back). Throws core::Error naming the id when
  // the vehicle is not in the net.
  virtual void place(const std::string& id, core::Vec2 centre_m, double heading_rad,
                     double speed_mps, const std::string& lane_id) = 0;
  // Removes the vehicle from the simulation (it is listed in arrived() after the next step).
  virtual void remove(const std::string& id) = 0;

  // Drawings for a watching user (sumo-gui): shapes in net coordinates that stay until replaced
  // or erased; ids are this World's own (one namespace for polylines and points). Worlds without
  // a GUI ignore them: can_draw() is false and the calls do nothing (the embedded libsumo World,
  // a headless sumo). close() removes what is still drawn (when it is not SUMO's end anyway).
  virtual bool can_draw() const { return false; }
  // Adds or replaces an open polyline (>= 2 points) of width_m, drawn above the roads at `layer`.
  virtual void draw_polyline(const std::string& /*id*/, const std::vector<core::Vec2>& /*points_m*/,
                             Rgba /*colour*/, double /*width_m*/, int /*layer*/) {}
  // Adds or replaces a disc of diameter_m at point_m.
  virtual void draw_point(const std::string& /*id*/, core::Vec2 /*point_m*/, Rgba /*colour*/,
                          double /*diameter_m*/, int /*layer*/) {}
  // Removes one drawing (unknown ids are ignored) or all of this World's drawings.
  virtual void erase_drawing(const std::string& /*id*/) {}
  virtual void erase_drawings() {}
  // Makes the GUI's view show at least the rectangle [min_m, max_m].
  virtual void show_area(core::Vec2 /*min_m*/, core::Vec2 /*max_m*/) {}
  // Saves the GUI's view as a PNG file (SUMO writes it when it draws the next step).
  virtual void screenshot(const std::filesystem::path& /*png*/) {}

  // Ends the simulation; start() may be called again afterwards. Safe to call twice. A libtraci
  // World attached to someone else's SUMO (WorldOptions::attach) only leaves it: SUMO goes on
  // with its other clients (with none left, SUMO ends, as TraCI does).
  virtual void close() = 0;
};

// The embedded libsumo implementation (default). libsumo is one simulation per process: at most
// one World of this kind runs at a time (start() of a second one throws core::Error).
std::unique_ptr<World> make_libsumo_world();

// The remote implementation: starts WorldOptions::sumo_binary (sumo or sumo-gui) and drives it
// over TraCI (libtraci). Several may run in one process (one thread at a time: libtraci 1.15 is
// not thread-safe). Starting costs about a second (libtraci retries its first connection), and
// every call is a TCP round trip (each step reads all vehicles with one subscription). libtraci
// 1.15 lacks getCollisions (SUMO #12861): its collisions() report each collision once, in the
// step it starts, with type "unknown" (the embedded World: every step while the shapes overlap).
std::unique_ptr<World> make_libtraci_world();

}  // namespace crossplan::sumo
