#include "replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "crossplan/core/error.hpp"
#include "crossplan/core/file.hpp"
#include "crossplan/core/text.hpp"
#include "crossplan/sim/interrupt.hpp"
#include "crossplan/sim/replay_release.hpp"
#include "crossplan/sim/run_output.hpp"

namespace crossplan::sim {
namespace {

constexpr const char* kMagic = "# crossplan replay recording v3";
constexpr const char* kHeader = "time_s,id,x_m,y_m,heading_rad,speed_mps,lane,event";

// Splits a CSV row (no quoting: SUMO ids hold no commas in our scenarios; checked on write).
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = line.find(',', begin);
    fields.push_back(line.substr(begin, comma - begin));
    if (comma == std::string::npos) {
      return fields;
    }
    begin = comma + 1;
  }
}

RecordedStep record_step(const sumo::World& world, const std::string& ego,
                         const std::unordered_set<std::string>& before) {
  RecordedStep step;
  step.time_s = world.time_s();
  for (const auto& v : world.vehicles()) {
    const RecordedVehicle pose{v.id, v.centre_m, v.heading_rad, v.speed_mps, v.lane_id};
    if (v.id != ego) {
      step.vehicles.push_back(pose);
    } else {
      step.ego = pose;
    }
  }
  for (const auto& id : world.arrived()) {
    if (before.count(id) > 0) {
      step.arrived.push_back(id);
    }
  }
  return step;
}

// `actual` (its size and vType) at a recorded pose.
sumo::VehicleSnapshot recorded_pose(const sumo::VehicleSnapshot& actual, const RecordedVehicle& r) {
  sumo::VehicleSnapshot at = actual;
  at.centre_m = r.centre_m;
  at.heading_rad = r.heading_rad;
  at.speed_mps = r.speed_mps;
  at.lane_id = r.lane_id;
  return at;
}

}  // namespace

const RecordedStep* Recording::at(double time_s, double step_length_s) const {
  if (steps.empty()) {
    return nullptr;
  }
  const double index = std::round((time_s - steps.front().time_s) / step_length_s);
  if (index < 0.0 || index >= static_cast<double>(steps.size())) {
    return nullptr;
  }
  const RecordedStep& step = steps[static_cast<std::size_t>(index)];
  return std::abs(step.time_s - time_s) < 0.5 * step_length_s ? &step : nullptr;
}

Recording record_traffic(sumo::World& world, const std::string& ego, double end_time_s,
                         const std::function<bool(const sumo::VehicleSnapshot&)>& ego_at_goal) {
  Recording recording;
  recording.handover_s = world.time_s();
  std::unordered_set<std::string> in_view;
  for (;;) {
    if (const int signal = pending_interrupt()) {
      throw Interrupted(signal);
    }
    if (!recording.sumo_goal_s) {
      if (const auto e = world.vehicle(ego); e && ego_at_goal(*e)) {
        recording.sumo_goal_s = world.time_s();
      }
    }
    if (world.time_s() >= end_time_s - 1e-9 || world.expected_vehicles() == 0) {
      return recording;
    }
    world.step();
    recording.steps.push_back(record_step(world, ego, in_view));
    in_view.clear();
    for (const auto& v : recording.steps.back().vehicles) {
      in_view.insert(v.id);
    }
  }
}

std::string recording_key(const std::vector<std::string>& parts) {
  // FNV-1a, 64 bit, over the parts with their lengths (so that boundaries count).
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  auto mix = [&](const std::string& text) {
    for (const unsigned char c : text) {
      hash = (hash ^ c) * 0x100000001b3ULL;
    }
  };
  mix(kMagic);  // another format version is another key
  for (const auto& part : parts) {
    mix(std::to_string(part.size()) + ":");
    mix(part);
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
  return buffer;
}

void write_recording(const std::filesystem::path& path, const Recording& recording) {
  using core::format_double;
  std::ostringstream out;
  out << kMagic << "\n# key " << recording.key << "\n# handover_s "
      << format_double(recording.handover_s) << "\n# sumo_goal_s "
      << (recording.sumo_goal_s ? format_double(*recording.sumo_goal_s) : "none") << "\n"
      << kHeader << "\n";
  for (const auto& step : recording.steps) {
    const std::string t = format_double(step.time_s);
    for (const auto& v : step.vehicles) {
      CROSSPLAN_ASSERT(
          v.id.find(',') == std::string::npos && v.lane_id.find(',') == std::string::npos,
          "vehicle or lane id with a comma");
      out << t << ',' << v.id << ',' << format_double(v.centre_m.x()) << ','
          << format_double(v.centre_m.y()) << ',' << format_double(v.heading_rad) << ','
          << format_double(v.speed_mps) << ',' << v.lane_id << ",\n";
    }
    for (const auto& id : step.arrived) {
      out << t << ',' << id << ",,,,,,arrived\n";
    }
    if (step.ego) {
      const RecordedVehicle& e = *step.ego;
      out << t << ',' << e.id << ',' << format_double(e.centre_m.x()) << ','
          << format_double(e.centre_m.y()) << ',' << format_double(e.heading_rad) << ','
          << format_double(e.speed_mps) << ',' << e.lane_id << ",ego\n";
    }
    if (step.vehicles.empty() && step.arrived.empty() && !step.ego) {
      out << t << ",,,,,,,empty\n";  // keeps one step per SUMO step
    }
  }
  std::filesystem::create_directories(path.parent_path());
  write_file_atomically(path, out.str());
}

Recording read_recording(const std::filesystem::path& path) {
  std::istringstream in(core::read_file(path));
  Recording recording;
  std::string line;
  int line_no = 0;
  auto fail = [&](const std::string& why) {
    throw core::Error(path.string() + ":" + std::to_string(line_no) + ": " + why);
  };
  auto number = [&](const std::string& text) {
    const auto value = core::to_double(text);
    if (!value) {
      fail("'" + text + "' is not a number");
    }
    return *value;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line_no == 1 && line != kMagic) {
      fail("not a crossplan replay recording");
    }
    if (line.rfind("# key ", 0) == 0) {
      recording.key = line.substr(6);
    } else if (line.rfind("# handover_s ", 0) == 0) {
      recording.handover_s = number(line.substr(13));
    } else if (line.rfind("# sumo_goal_s ", 0) == 0) {
      const std::string text = line.substr(14);
      if (text != "none") {
        recording.sumo_goal_s = number(text);
      }
    }
    if (line.empty() || line[0] == '#' || line == kHeader) {
      continue;
    }
    const auto f = fields_of(line);
    if (f.size() != 8) {
      fail("expected 8 fields");
    }
    const double t = number(f[0]);
    if (recording.steps.empty() || std::abs(recording.steps.back().time_s - t) > 1e-9) {
      recording.steps.push_back(RecordedStep{t, {}, {}, std::nullopt});
    }
    if (f[7] == "arrived") {
      recording.steps.back().arrived.push_back(f[1]);
    } else if (f[7].empty() || f[7] == "ego") {
      const RecordedVehicle pose{f[1], core::Vec2(number(f[2]), number(f[3])), number(f[4]),
                                 number(f[5]), f[6]};
      if (f[7] == "ego") {
        recording.steps.back().ego = pose;
      } else {
        recording.steps.back().vehicles.push_back(pose);
      }
    } else if (f[7] != "empty") {
      fail("unknown event '" + f[7] + "'");
    }
  }
  return recording;
}

LaneLinks lane_links(const road::Net& net) {
  LaneLinks links;
  for (const road::Connection& c : net.connections) {
    const road::Edge& from = net.edge(c.from_edge);
    const road::Edge& to = net.edge(c.to_edge);
    const std::string& from_lane =
        net.lanes[static_cast<size_t>(from.lanes.at(static_cast<size_t>(c.from_lane)))].id;
    links[from_lane].push_back(
        c.via.empty()
            ? net.lanes[static_cast<size_t>(to.lanes.at(static_cast<size_t>(c.to_lane)))].id
            : c.via);
  }
  return links;
}

ReplayWorld::ReplayWorld(sumo::World& inner, const Recording& recording, std::string ego,
                         const LaneLinks& links)
    : inner_(inner), recording_(recording), ego_(std::move(ego)), links_(links) {}

void ReplayWorld::step() {
  const double dt = inner_.step_length_s();
  const double t_next = inner_.time_s() + dt;
  const RecordedStep* next =
      t_next > recording_.handover_s + 0.5 * dt ? recording_.at(t_next, dt) : nullptr;
  if (next) {
    apply(*next);
  }
  inner_.step();
  if (next) {
    measure(*next);
  }
}

void ReplayWorld::apply(const RecordedStep& next) {
  // The recorded poses now (before the step); none at the handover, where both runs are the same.
  std::unordered_map<std::string, const RecordedVehicle*> before;
  const RecordedStep* now = recording_.at(inner_.time_s(), inner_.step_length_s());
  if (now) {
    for (const auto& v : now->vehicles) {
      before.emplace(v.id, &v);
    }
  }
  std::set<std::string> replaying;
  const auto ego = inner_.vehicle(ego_);
  for (const auto& v : next.vehicles) {
    // Only vehicles in the net: one the recording has first after this step is inserted by SUMO
    // itself in it (a <flow>'s vehicle does not even exist before); measure() counts it missing
    // if it is not there after the step.
    const auto actual = v.id == ego_ ? std::nullopt : inner_.vehicle(v.id);
    if (!actual || released_.count(v.id) > 0) {
      continue;
    }
    if (ego && must_release(recorded_pose(*actual, v), *ego,
                            now && now->ego ? std::optional(recorded_pose(*ego, *now->ego))
                                            : std::nullopt)) {
      released_.insert(v.id);  // SUMO's driver from now on (handed back below if it was replayed)
      continue;
    }
    const auto it = before.find(v.id);
    const RecordedVehicle* was = it == before.end() ? nullptr : it->second;
    // Not recorded now but in the net (SUMO inserted it earlier than in the recording): off track.
    const bool inserted_early = now && !was;
    if (!inserted_early && on_track(*actual, was, v) && ballistic_move(was, v)) {
      // SUMO's own move at the recorded speed (speed mode 32, ballistic) is the recorded move.
      inner_.take_control(v.id, sumo::World::LaneChanges::kNone);
      inner_.set_speed(v.id, v.speed_mps);
    } else {
      inner_.place(v.id, v.centre_m, v.heading_rad, v.speed_mps, v.lane_id);
      ++placements_;
    }
    replaying.insert(v.id);
    replayed_.insert(v.id);
  }
  for (const auto& id : placed_) {
    if (replaying.count(id) > 0 || !inner_.vehicle(id)) {
      continue;
    }
    if (std::find(next.arrived.begin(), next.arrived.end(), id) != next.arrived.end()) {
      inner_.remove(id);
    } else {
      inner_.release_control(id);  // it left the view: SUMO's driver again
    }
  }
  placed_ = std::move(replaying);
}

bool ReplayWorld::on_track(const sumo::VehicleSnapshot& actual, const RecordedVehicle* was,
                           const RecordedVehicle& next) const {
  constexpr double kOnTrackM = 1e-4;
  if (was &&
      ((actual.centre_m - was->centre_m).norm() > kOnTrackM || actual.lane_id != was->lane_id)) {
    return false;  // the vehicle is off its recorded pose (or lane)
  }
  // The recording changes its lane within an edge, or moves it onto another normal lane (the next
  // edge, whose lane SUMO might choose otherwise): placed. Onto an internal lane SUMO follows the
  // link of the lane it is on: on track if that link leads to the recorded lane.
  if (actual.lane_id == next.lane_id) {
    return true;
  }
  const bool internal = !next.lane_id.empty() && next.lane_id[0] == ':';
  const auto links = links_.find(actual.lane_id);
  return internal && links != links_.end() &&
         std::find(links->second.begin(), links->second.end(), next.lane_id) != links->second.end();
}

bool ReplayWorld::ballistic_move(const RecordedVehicle* was, const RecordedVehicle& next) const {
  // Chord against arc over one step on a tight curve, and the centre's path against the front's,
  // stay well below this; a stop within the step (0.56 -> 0 m/s: SUMO's move covers 2.8 cm where
  // the recorded vehicle, which stood for part of the step, covered 1.7 cm) does not.
  constexpr double kBallisticToleranceM = 0.004;
  if (!was || next.speed_mps > 0.0) {
    return true;  // only a stop within the step is not ballistic (placing more often trips SUMO
                  // 1.15's assertion in MSVehicle::getBackPositionOnLane)
  }
  const double ballistic_m = 0.5 * (was->speed_mps + next.speed_mps) * inner_.step_length_s();
  const double recorded_m = (next.centre_m - was->centre_m).norm();
  return std::abs(ballistic_m - recorded_m) <= kBallisticToleranceM;
}

void ReplayWorld::measure(const RecordedStep& expected) {
  for (const auto& v : expected.vehicles) {
    if (v.id == ego_ || released_.count(v.id) > 0) {
      continue;
    }
    const auto actual = inner_.vehicle(v.id);
    if (!actual) {
      ++missing_;
      continue;
    }
    if (placed_.count(v.id) == 0) {
      continue;  // inserted by SUMO in this step (its insertion may react to the ego)
    }
    max_error_m_ = std::max(max_error_m_, (actual->centre_m - v.centre_m).norm());
  }
}

}  // namespace crossplan::sim
