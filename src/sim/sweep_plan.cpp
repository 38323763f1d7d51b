// DIR/sweep-plan.json (sweep_plan.hpp).
#include "crossplan/sim/sweep_plan.hpp"

#include <fstream>

#include "crossplan/core/error.hpp"
#include "crossplan/sim/run_output.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;

// What differs between two specs, for the error message ("" when they are equal).
std::string difference(const SweepSpec& recorded, const SweepSpec& now) {
  if (recorded.scenarios != now.scenarios) {
    return "the scenarios differ";
  }
  if (recorded.grid_keys() != now.grid_keys()) {
    return "the swept keys differ";
  }
  for (std::size_t a = 0; a < now.axes.size(); ++a) {
    if (recorded.axes[a].values != now.axes[a].values) {
      return "the values of --grid " + now.axes[a].key + " differ";
    }
  }
  if (recorded.seeds != now.seeds) {
    return "the seeds differ";
  }
  if (recorded.fixed_sets != now.fixed_sets) {
    return "the --set settings differ";
  }
  if (recorded.egos != now.egos) {
    return "the --ego-list cases differ";
  }
  return "";
}

}  // namespace

std::string canonical_scenario(const std::string& scenario) {
  fs::path p = fs::absolute(scenario).lexically_normal();
  if (p.filename().empty() && p.has_parent_path() && p != p.root_path()) {
    p = p.parent_path();  // "dir/" -> "dir"
  }
  return p.string();
}

SweepSpec canonical(SweepSpec spec) {
  for (auto& s : spec.scenarios) {
    s = canonical_scenario(s);
  }
  for (auto& c : spec.egos) {
    c.sumocfg = canonical_scenario(c.sumocfg);
  }
  if (!spec.ego_list.empty()) {
    spec.ego_list = canonical_scenario(spec.ego_list);
  }
  return spec;
}

fs::path plan_path(const fs::path& dir) {
  return dir / "sweep-plan.json";
}

nlohmann::ordered_json to_json(const SweepPlan& plan) {
  nlohmann::ordered_json j;
  j["scenarios"] = plan.spec.scenarios;
  j["grid"] = nlohmann::ordered_json::array();
  for (const auto& axis : plan.spec.axes) {
    j["grid"].push_back({{"key", axis.key}, {"values", axis.values}});
  }
  j["seeds"] = plan.spec.seeds;
  j["set"] = plan.spec.fixed_sets;
  if (!plan.spec.egos.empty()) {
    j["ego_list"] = plan.spec.ego_list;
    j["egos"] = nlohmann::ordered_json::array();
    for (const auto& c : plan.spec.egos) {
      j["egos"].push_back({{"sumocfg", c.sumocfg}, {"ego", c.ego}, {"junctions", c.junctions}});
    }
  }
  j["shards"] = plan.shards;
  return j;
}

SweepPlan plan_from_json(const nlohmann::json& json, const std::string& where) {
  try {
    SweepPlan plan;
    plan.spec.scenarios = json.at("scenarios").get<std::vector<std::string>>();
    for (const auto& axis : json.at("grid")) {
      plan.spec.axes.push_back(
          {axis.at("key").get<std::string>(), axis.at("values").get<std::vector<std::string>>()});
    }
    plan.spec.seeds = json.at("seeds").get<std::vector<std::uint64_t>>();
    plan.spec.fixed_sets = json.at("set").get<std::vector<std::string>>();
    if (json.contains("egos")) {  // an --ego-list sweep
      plan.spec.ego_list = json.at("ego_list").get<std::string>();
      for (const auto& c : json.at("egos")) {
        plan.spec.egos.push_back({c.at("sumocfg").get<std::string>(),
                                  c.at("ego").get<std::string>(),
                                  c.at("junctions").get<std::string>()});
      }
    }
    plan.shards = json.at("shards").get<int>();
    if (plan.shards < 1) {
      throw core::Error(where + ": shards must be at least 1");
    }
    return plan;
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(where + ": not a crossplan sweep plan (" + e.what() + ")");
  }
}

SweepPlan read_plan(const fs::path& dir) {
  const fs::path path = plan_path(dir);
  std::ifstream in(path);
  if (!in) {
    throw core::Error(path.string() +
                      " is missing: not the directory of a sharded sweep (`crossplan sweep "
                      "--shard I/N` or `--slurm` writes it)");
  }
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(path.string() + ": not JSON (" + e.what() + ")");
  }
  return plan_from_json(json, path.string());
}

void check_or_record_plan(const fs::path& dir, const SweepSpec& spec, int shards) {
  const SweepSpec now = canonical(spec);
  if (fs::exists(plan_path(dir))) {
    const SweepPlan recorded = read_plan(dir);
    const std::string diff = difference(recorded.spec, now);
    if (!diff.empty()) {
      throw core::Error(dir.string() + " holds another sweep (" + plan_path(dir).string() + ": " +
                        diff + "); use another --out");
    }
    if (shards > 0 && recorded.shards != shards) {
      throw core::Error(dir.string() + " is split into " + std::to_string(recorded.shards) +
                        " shards (" + plan_path(dir).string() + "), not " + std::to_string(shards) +
                        "; use the same count or another --out");
    }
    return;
  }
  if (shards > 0) {
    fs::create_directories(dir);
    write_file_atomically(plan_path(dir), to_json(SweepPlan{now, shards}).dump(2) + "\n");
  }
}

}  // namespace crossplan::sim
