#include "crossplan/sim/scenario.hpp"

#include <pugixml.hpp>

#include <boost/property_tree/ini_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <cmath>
#include <set>
#include <sstream>

#include "crossplan/core/error.hpp"
#include "crossplan/core/file.hpp"
#include "crossplan/core/text.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;
using core::trim;

std::vector<std::string> split_list(const std::string& text, const std::string& separators) {
  std::vector<std::string> items;
  std::string current;
  for (const char c : text + separators.substr(0, 1)) {
    if (separators.find(c) != std::string::npos) {
      const std::string item = trim(current);
      if (!item.empty()) {
        items.push_back(item);
      }
      current.clear();
    } else {
      current += c;
    }
  }
  return items;
}

fs::path existing_file(const fs::path& path, const std::string& what) {
  core::require_readable_file(path, what);
  return fs::absolute(path).lexically_normal();
}

// The ini text without a leading UTF-8 byte order mark, with `;` comments removed: a `;` at the
// start of a line or after a blank (space, tab) starts a comment; one inside a value ("e;go")
// is part of it.
std::string strip_comments(std::string text) {
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) {
    text.erase(0, 3);
  }
  std::string out;
  bool in_comment = false;
  char previous = '\n';
  for (const char c : text) {
    if (c == '\n') {
      in_comment = false;
    } else if (c == ';' && (previous == '\n' || previous == ' ' || previous == '\t')) {
      in_comment = true;
    }
    if (!in_comment) {
      out.push_back(c);
    }
    previous = c;
  }
  return out;
}

boost::property_tree::ptree read_ini(const fs::path& ini) {
  std::stringstream cleaned(strip_comments(core::read_file(ini)));
  boost::property_tree::ptree tree;
  try {
    boost::property_tree::ini_parser::read_ini(cleaned, tree);
  } catch (const boost::property_tree::ini_parser_error& error) {
    throw core::Error(ini.string() + ":" + std::to_string(error.line()) + ": " + error.message());
  }
  return tree;
}

pugi::xml_document load_xml(const fs::path& file) {
  pugi::xml_document doc;
  const std::string text = core::read_file(file);  // plain or gzipped
  const pugi::xml_parse_result result = doc.load_buffer(text.data(), text.size());
  if (!result) {
    throw core::Error(file.string() + ": malformed XML at byte " + std::to_string(result.offset) +
                      ": " + result.description());
  }
  return doc;
}

void read_sumocfg(ScenarioSpec& spec) {
  const pugi::xml_document doc = load_xml(spec.sumocfg);
  const pugi::xml_node root = doc.document_element();
  // SUMO accepts the options inside <input> or directly below the root.
  auto option = [&](const char* name) -> std::string {
    for (const pugi::xml_node& parent : {root.child("input"), root}) {
      if (const pugi::xml_node node = parent.child(name)) {
        return node.attribute("value").as_string();
      }
    }
    return "";
  };
  const fs::path base = spec.sumocfg.parent_path();
  const std::string net = trim(option("net-file"));
  if (net.empty()) {
    throw core::Error(spec.sumocfg.string() + ": no <net-file value=...>");
  }
  spec.net_file = existing_file(base / net, "net-file of " + spec.sumocfg.string());
  for (const std::string& route : split_list(option("route-files"), ", ")) {
    spec.route_files.push_back(
        existing_file(base / route, "route-file of " + spec.sumocfg.string()));
  }
  for (const std::string& file : split_list(option("additional-files"), ", ")) {
    spec.additional_files.push_back(
        existing_file(base / file, "additional-file of " + spec.sumocfg.string()));
  }
  // SUMO 1.15's XML reader aborts on such names with an exception of no known type.
  std::vector<fs::path> for_sumo = {spec.sumocfg, spec.net_file};
  for_sumo.insert(for_sumo.end(), spec.route_files.begin(), spec.route_files.end());
  for_sumo.insert(for_sumo.end(), spec.additional_files.begin(), spec.additional_files.end());
  for (const auto& path : for_sumo) {
    if (!core::is_valid_utf8(path.string())) {
      throw core::Error(path.string() +
                        ": the path is not valid UTF-8, which SUMO cannot open; rename it");
    }
  }
}

}  // namespace

namespace {

void read_scenario_key(ScenarioSpec& spec, const std::string& key, const std::string& value) {
  const std::string& file = spec.ini_file.string();
  if (key == "sumocfg") {
    if (value.empty()) {
      throw core::Error(file + ": [scenario] sumocfg is empty");
    }
    spec.sumocfg = existing_file(spec.dir / value, file + ": sumocfg");
  } else if (key == "ego") {
    spec.ego = value;
  } else if (key == "junctions") {
    spec.junctions = split_list(value, ", ");
  } else if (key == "ego_speed_mps" || key == "end_s" || key == "traffic") {
    apply_scenario_setting(spec, key, value, file + ": [scenario] " + key);
  } else {
    throw core::Error(file + ": unknown key '" + key +
                      "' in [scenario] (known: sumocfg, ego, junctions, ego_speed_mps, end_s, "
                      "traffic)");
  }
}

}  // namespace

void apply_scenario_setting(ScenarioSpec& spec, const std::string& key, const std::string& value,
                            const std::string& context) {
  if (key == "ego_speed_mps" || key == "end_s") {
    const core::SettingBounds& b = scenario_setting_bounds()[key == "end_s" ? 1 : 0];
    (key == "end_s" ? spec.end_s : spec.ego_speed_mps) =
        core::parse_double(value, context, b.min, b.max);
  } else if (key == "traffic") {
    spec.traffic = parse_traffic(value, context);
  } else {
    throw core::Error(context + ": scenario." + key +
                      " cannot be set here (settable: scenario.end_s, scenario.ego_speed_mps, "
                      "scenario.traffic)");
  }
}

const std::vector<core::SettingBounds>& scenario_setting_bounds() {
  static const std::vector<core::SettingBounds> bounds = {
      {"scenario.ego_speed_mps", 0.0, kMaxEgoSpeedMps, false},
      {"scenario.end_s", kMinEndS, kMaxEndS, false},
  };
  return bounds;
}

ScenarioSpec read_scenario(const fs::path& dir_or_ini) {
  std::error_code ec;
  const fs::path ini = fs::is_directory(dir_or_ini, ec) ? dir_or_ini / "scenario.ini" : dir_or_ini;
  ScenarioSpec spec;
  spec.ini_file = existing_file(ini, "scenario file");
  if (spec.ini_file.extension() == ".sumocfg") {
    // A SUMO configuration given where a scenario is expected: say how to run it.
    throw core::Error(spec.ini_file.string() +
                      " is a SUMO configuration, not a scenario.ini: run it with --sumocfg " +
                      spec.ini_file.string() + " --ego VEHICLE_ID");
  }
  spec.dir = spec.ini_file.parent_path();
  spec.name = spec.dir.filename().string();
  const std::string& file = spec.ini_file.string();

  bool has_scenario = false;
  for (const auto& [section, keys] : read_ini(spec.ini_file)) {
    if (keys.empty() && !keys.data().empty()) {
      throw core::Error(file + ": key '" + section + "' is outside of any [section]");
    }
    if (section != "scenario") {
      for (const auto& [key, value] : keys) {
        spec.settings[section + "." + key] = trim(value.data());
      }
      continue;
    }
    has_scenario = true;
    std::set<std::string> seen;
    for (const auto& [key, node] : keys) {
      seen.insert(key);
      read_scenario_key(spec, key, trim(node.data()));
    }
    if (!seen.contains("sumocfg")) {
      throw core::Error(file + ": [scenario] has no sumocfg");
    }
    if (spec.ego.empty()) {
      throw core::Error(file + ": [scenario] has no ego");
    }
  }
  if (!has_scenario) {
    throw core::Error(file + ": no [scenario] section");
  }
  read_sumocfg(spec);
  return spec;
}

ScenarioSpec scenario_from_sumocfg(const fs::path& sumocfg, const std::string& ego,
                                   const std::vector<std::string>& junctions) {
  ScenarioSpec spec;
  spec.sumocfg = existing_file(sumocfg, "sumocfg");
  spec.dir = spec.sumocfg.parent_path();
  spec.name = spec.dir.filename().string();
  spec.ego = trim(ego);
  if (spec.ego.empty()) {
    throw core::Error("no ego vehicle given (--ego ID) for " + spec.sumocfg.string());
  }
  spec.junctions = junctions;
  spec.settings["model.a_lat_max_mps2"] = core::format_double(kSumoTurnLateralAccelMps2);
  read_sumocfg(spec);
  return spec;
}

Traffic parse_traffic(const std::string& text, const std::string& context) {
  if (text == "interactive") {
    return Traffic::kInteractive;
  }
  if (text == "replay") {
    return Traffic::kReplay;
  }
  throw core::Error(context + " '" + text + "': expected interactive or replay");
}

std::string to_string(Traffic traffic) {
  return traffic == Traffic::kReplay ? "replay" : "interactive";
}

std::vector<std::string> split_ids(const std::string& text) {
  return split_list(text, ", ");
}

std::vector<std::string> ego_route_edges(const ScenarioSpec& spec) {
  std::vector<pugi::xml_document> docs(spec.route_files.size());
  for (size_t i = 0; i < docs.size(); ++i) {
    docs[i] = load_xml(spec.route_files[i]);
  }
  std::string files;
  for (const fs::path& file : spec.route_files) {
    files += (files.empty() ? "" : ", ") + file.string();
  }
  for (const pugi::xml_document& doc : docs) {
    const pugi::xml_node vehicle =
        doc.document_element().find_child_by_attribute("vehicle", "id", spec.ego.c_str());
    if (!vehicle) {
      continue;
    }
    if (const pugi::xml_node route = vehicle.child("route")) {
      return split_list(route.attribute("edges").as_string(), " ");
    }
    const std::string route_id = vehicle.attribute("route").as_string();
    if (route_id.empty()) {
      throw core::Error("ego '" + spec.ego + "' has neither a <route> nor route=\"...\" in " +
                        files);
    }
    for (const pugi::xml_document& other : docs) {
      const pugi::xml_node route =
          other.document_element().find_child_by_attribute("route", "id", route_id.c_str());
      if (route) {
        const auto edges = split_list(route.attribute("edges").as_string(), " ");
        if (edges.empty()) {
          throw core::Error("route '" + route_id + "' of ego '" + spec.ego + "' has no edges");
        }
        return edges;
      }
    }
    throw core::Error("route '" + route_id + "' of ego '" + spec.ego + "' not found in " + files);
  }
  throw core::Error("ego vehicle '" + spec.ego + "' not found in the route files (" +
                    (files.empty() ? std::string("none") : files) + ")");
}

}  // namespace crossplan::sim
