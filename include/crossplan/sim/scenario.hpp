#pragma once
// A bundled or user scenario: sumo_scenarios/<name>/scenario.ini plus the SUMO files it names.
// Keys of [scenario] (paths relative to the ini file). A `;` at the start of a line or after a
// blank starts a comment (`ego = e;go` is the id "e;go"); a UTF-8 byte order mark is skipped.
//   sumocfg        required: the .sumocfg (its net-file and route-files are read from it)
//   ego            required: vehicle id in the route files that the planner drives
//   junctions      comma-separated area junction ids; empty/absent = road::default_area on the
//                  ego route
//   ego_speed_mps  the ego's start speed for bench-world (a run takes the ego at its speed),
//                  in [0, kMaxEgoSpeedMps]
//   end_s          simulated time limit after the handover to crossplan (default 60), in
//                  [kMinEndS, kMaxEndS]
//   traffic        interactive (default: SUMO's drivers react to the ego) or replay (the others
//                  replay the unmodified scenario's trajectories and ignore the ego; episode.hpp)
// Any other section ([planner], [model], ...): keys kept verbatim as "section.key" = value.
// Unknown keys in [scenario] are rejected (named); keys of other sections are validated by
// whoever consumes them (sim::apply_planner_setting, ...).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "crossplan/core/setting_bounds.hpp"

namespace crossplan::sim {

// Bounds of the numeric [scenario] keys.
inline constexpr double kMaxEgoSpeedMps = 70.0;  // 252 km/h: beyond any road vehicle's speed
inline constexpr double kMinEndS = 0.1;
inline constexpr double kMaxEndS = 86400.0;  // one simulated day

// How the other vehicles drive (issue 9 § Traffic modes).
enum class Traffic {
  kInteractive,  // SUMO's drivers, reacting to the ego
  kReplay,       // the unmodified scenario's recorded trajectories (sim/replay.hpp)
};

// "interactive" / "replay"; core::Error naming `context` and the value otherwise.
Traffic parse_traffic(const std::string& text, const std::string& context);
std::string to_string(Traffic traffic);

struct ScenarioSpec {
  std::string name;                // the scenario directory's name, e.g. "roundabout"
  std::filesystem::path dir;       // directory holding scenario.ini (absolute)
  std::filesystem::path ini_file;  // the scenario.ini itself (absolute)
  std::filesystem::path sumocfg;   // absolute
  std::filesystem::path net_file;  // from the sumocfg's <net-file>, absolute
  std::vector<std::filesystem::path> route_files;       // from <route-files>, absolute, in order
  std::vector<std::filesystem::path> additional_files;  // from <additional-files>, likewise
  std::string ego;                                      // vehicle id of the ego
  std::vector<std::string> junctions;  // area junction ids; empty = default area on the ego route
  double ego_speed_mps = 8.0;
  double end_s = 60.0;
  Traffic traffic = Traffic::kInteractive;
  // Every key of the other sections as "section.key" -> value (trimmed), e.g. "planner.episodes".
  std::map<std::string, std::string> settings;
};

// Sets one of the [scenario] keys that are not files or ids — "end_s", "ego_speed_mps" (bounded
// by scenario_setting_bounds()) or "traffic" — from text (`crossplan run --set scenario.end_s=90`
// and the ini file both use this). core::Error starting with `context` for a bad value or
// another key.
void apply_scenario_setting(ScenarioSpec& spec, const std::string& key, const std::string& value,
                            const std::string& context);

// The bounds table of the numeric [scenario] keys: ego_speed_mps, then end_s.
const std::vector<core::SettingBounds>& scenario_setting_bounds();

// dir_or_ini: a scenario directory (reads <dir>/scenario.ini) or an .ini file. Throws core::Error
// naming the file/key at fault: missing or malformed ini, unknown [scenario] key, missing
// sumocfg/ego, a sumocfg without net-file, a file that does not exist, a bad number.
ScenarioSpec read_scenario(const std::filesystem::path& dir_or_ini);

// The ego's lateral comfort in a run without a scenario.ini (`--sumocfg`, a user's own SUMO
// scenario): netconvert's default junctions.limit-turn-speed (m/s²), the one SUMO's drivers
// follow through the turn speeds of the net's junction lanes. Table 1's 0.5 m/s² (the paper's
// scenarios, every scenario.ini) made the ego cross Bologna's roundabout at 3.5-4 m/s where
// SUMO's drivers go 8-10 m/s. `--set model.a_lat_max_mps2=0.5` restores the paper's value.
inline constexpr double kSumoTurnLateralAccelMps2 = 5.5;

// A scenario without a scenario.ini (`crossplan run --sumocfg FILE --ego ID`): name = the
// sumocfg's directory name, dir = that directory, ini_file empty, the defaults for the rest
// except settings["model.a_lat_max_mps2"] = kSumoTurnLateralAccelMps2.
// Throws core::Error like read_scenario for a missing or malformed sumocfg, or an empty ego.
ScenarioSpec scenario_from_sumocfg(const std::filesystem::path& sumocfg, const std::string& ego,
                                   const std::vector<std::string>& junctions);

// Comma- or blank-separated ids ("J1,J2" -> {"J1", "J2"}).
std::vector<std::string> split_ids(const std::string& text);

// The edges of the ego's route (offline tools: `crossplan paths`, bench-model; a run reads the
// route from SUMO): <vehicle id=ego> with a nested <route edges=...> or a route="id"
// reference to a <route id=... edges=...> in any of the route files. Throws core::Error when the
// ego or its route is not found (naming the ego and the route files).
std::vector<std::string> ego_route_edges(const ScenarioSpec& spec);

}  // namespace crossplan::sim
