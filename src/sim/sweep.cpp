// A sweep's plan: grid parsing, expansion and sharding (sweep.hpp).
#include "crossplan/sim/sweep.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "crossplan/core/error.hpp"
#include "crossplan/core/text.hpp"

namespace crossplan::sim {
namespace {

std::vector<std::string> split_list(std::string_view text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    out.push_back(core::trim(std::string(text.substr(start, comma - start))));
    if (comma == std::string_view::npos) {
      return out;
    }
    start = comma + 1;
  }
}

std::string safe_name(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '=' || c == '+' || c == '-';
    if (!ok) {
      c = '_';
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> parse_list(std::string_view text, const std::string& what) {
  std::vector<std::string> items = split_list(text);
  std::set<std::string> seen;
  for (const auto& v : items) {
    if (v.empty()) {
      throw core::Error(what + ": an empty item");
    }
    if (!seen.insert(v).second) {
      throw core::Error(what + ": '" + v + "' appears twice");
    }
  }
  return items;
}

GridAxis parse_grid_axis(std::string_view text) {
  const std::string where = "--grid " + std::string(text);
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos) {
    throw core::Error(where + ": expected KEY=V1,V2,... (e.g. planner.horizon=3,5,8)");
  }
  GridAxis axis;
  axis.key = core::trim(std::string(text.substr(0, eq)));
  if (axis.key.empty()) {
    throw core::Error(where + ": the key is empty");
  }
  axis.values = parse_list(text.substr(eq + 1), where);
  return axis;
}

std::vector<std::uint64_t> parse_seed_list(std::string_view text) {
  const std::string where = "--seed-list " + std::string(text);
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  for (const auto& item : split_list(text)) {
    if (item.empty()) {
      throw core::Error(where + ": an empty seed");
    }
    const std::uint64_t s = core::parse_uint64(item, where);
    if (!seen.insert(s).second) {
      throw core::Error(where + ": seed " + item + " appears twice");
    }
    seeds.push_back(s);
  }
  return seeds;
}

std::string run_id(const std::string& scenario,
                   const std::vector<std::pair<std::string, std::string>>& settings,
                   std::uint64_t seed) {
  std::string name = std::filesystem::path(scenario).lexically_normal().filename().string();
  if (name.empty()) {  // "dir/"
    name = std::filesystem::path(scenario).lexically_normal().parent_path().filename().string();
  }
  std::string id = safe_name(name);
  for (const auto& [key, value] : settings) {
    id += "__" + safe_name(key) + "=" + safe_name(value);
  }
  return id + "__seed" + std::to_string(seed);
}

std::string ego_case_label(const EgoCase& c) {
  std::string label = std::filesystem::path(c.sumocfg).stem().string() + "-" + c.ego;
  if (!c.junctions.empty()) {
    label += "-" + c.junctions;
  }
  std::replace(label.begin(), label.end(), '/', '_');
  return label;
}

namespace {

// The name components of a target, innermost first: a scenario directory's name, then its parent
// directories' names; an ego case's label, then its sumocfg's directories'.
std::vector<std::string> name_components(const std::filesystem::path& path, std::string inner) {
  std::vector<std::string> out = {std::move(inner)};
  for (std::filesystem::path p = path.parent_path(); !p.empty() && p.has_filename();
       p = p.parent_path()) {
    out.push_back(p.filename().string());
  }
  return out;
}

// A scenario directory without a trailing '/'.
std::filesystem::path scenario_path(const std::string& scenario) {
  const std::filesystem::path p = std::filesystem::path(scenario).lexically_normal();
  return p.has_filename() ? p : p.parent_path();
}

// One name per target for the run ids: the innermost component, or, as long as two targets'
// names are equal, that many more parent directories ("b_roundabout" beside "a_roundabout").
std::vector<std::string> distinct_names(const std::vector<std::vector<std::string>>& components) {
  std::size_t deepest = 0;
  for (const auto& c : components) {
    deepest = std::max(deepest, c.size());
  }
  std::vector<std::string> names;
  for (std::size_t depth = 1; depth <= deepest; ++depth) {
    names.clear();
    for (const auto& c : components) {
      std::string name;
      for (std::size_t k = std::min(depth, c.size()); k-- > 0;) {
        name += c[k] + (k == 0 ? "" : "_");
      }
      names.push_back(name);
    }
    if (std::set<std::string>(names.begin(), names.end()).size() == names.size()) {
      break;
    }
  }
  return names;  // still equal at full depth: expand_sweep reports the shared id
}

}  // namespace

const std::vector<std::string>& ego_case_columns() {
  static const std::vector<std::string> columns = {"sumocfg", "ego", "junctions"};
  return columns;
}

std::vector<SweepRun> expand_sweep(const std::vector<std::string>& scenarios,
                                   const std::vector<GridAxis>& axes,
                                   const std::vector<std::uint64_t>& seeds,
                                   const std::vector<EgoCase>& egos) {
  if (!scenarios.empty() && !egos.empty()) {
    throw core::Error("sweep: give scenario directories or an --ego-list, not both");
  }
  if (scenarios.empty() && egos.empty()) {
    throw core::Error("sweep: no scenario");
  }
  // One entry per scenario: its name in the table and, for an ego case, the case.
  std::vector<std::pair<std::string, std::optional<EgoCase>>> targets;
  std::vector<std::vector<std::string>> components;
  for (const auto& s : scenarios) {
    targets.emplace_back(s, std::nullopt);
    components.push_back(name_components(scenario_path(s), scenario_path(s).filename().string()));
  }
  for (const auto& c : egos) {
    components.push_back(name_components(c.sumocfg, ego_case_label(c)));
    targets.emplace_back("", c);
  }
  const std::vector<std::string> names = distinct_names(components);
  for (std::size_t t = scenarios.size(); t < targets.size(); ++t) {
    targets[t].first = names[t];  // an ego case's scenario column is its (distinct) name
  }
  if (seeds.empty()) {
    throw core::Error("sweep: no seed");
  }
  std::set<std::string> keys;
  for (const auto& axis : axes) {
    if (!keys.insert(axis.key).second) {
      throw core::Error("--grid " + axis.key + ": the key is swept twice");
    }
  }
  std::vector<SweepRun> runs;
  std::set<std::string> ids;
  std::vector<std::size_t> digit(axes.size(), 0);  // mixed-radix counter over the axes
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const auto& [scenario, ego_case] = targets[t];
    std::fill(digit.begin(), digit.end(), 0);
    while (true) {
      std::vector<std::pair<std::string, std::string>> settings;
      for (std::size_t a = 0; a < axes.size(); ++a) {
        settings.emplace_back(axes[a].key, axes[a].values[digit[a]]);
      }
      for (const std::uint64_t seed : seeds) {
        SweepRun run{run_id(names[t], settings, seed), scenario, settings, seed, ego_case};
        if (!ids.insert(run.id).second) {
          throw core::Error("sweep: two runs would share the id " + run.id +
                            " (values or scenario names that differ only in characters other "
                            "than letters, digits and ._=+-)");
        }
        runs.push_back(std::move(run));
      }
      std::size_t a = axes.size();
      while (a > 0 && ++digit[a - 1] == axes[a - 1].values.size()) {
        digit[a - 1] = 0;
        --a;
      }
      if (a == 0) {
        break;
      }
    }
  }
  return runs;
}

std::vector<std::string> SweepSpec::grid_keys() const {
  std::vector<std::string> keys;
  for (const auto& axis : axes) {
    keys.push_back(axis.key);
  }
  return keys;
}

std::vector<std::string> SweepSpec::key_columns() const {
  std::vector<std::string> columns;
  if (!egos.empty()) {
    columns = ego_case_columns();
  }
  const std::vector<std::string> keys = grid_keys();
  columns.insert(columns.end(), keys.begin(), keys.end());
  return columns;
}

Shard parse_shard(std::string_view text) {
  const std::string where = "--shard " + std::string(text);
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) {
    throw core::Error(where + ": expected I/N (e.g. 2/8)");
  }
  Shard shard;
  shard.count = core::parse_int(text.substr(slash + 1), where, 1, 1000000);
  shard.index = core::parse_int(text.substr(0, slash), where, 1, shard.count);
  return shard;
}

std::vector<SweepRun> select_shard(const std::vector<SweepRun>& runs, const Shard& shard) {
  std::vector<SweepRun> out;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (static_cast<int>(k % static_cast<std::size_t>(shard.count)) + 1 == shard.index) {
      out.push_back(runs[k]);
    }
  }
  return out;
}

}  // namespace crossplan::sim
