#include "crossplan/sim/scenario.hpp"

#include <pugixml.hpp>

#include <boost/property_tree/ini_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <cmath>
#include <fstream>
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

double parse_number(const std::string& text, const fs::path& file, const std::string& key) {
  const std::optional<double> value = core::to_double(text);
  if (!value) {
    throw core::Error(file.string() + ": [scenario] " + key + " = '" + text + "' is not a number");
  }
  return *value;
}

fs::path existing_file(const fs::path& path, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw core::Error(what + " '" + path.string() + "' does not exist");
  }
  return fs::absolute(path).lexically_normal();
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
}

}  // namespace

ScenarioSpec read_scenario(const fs::path& dir_or_ini) {
  std::error_code ec;
  const fs::path ini = fs::is_directory(dir_or_ini, ec) ? dir_or_ini / "scenario.ini" : dir_or_ini;
  ScenarioSpec spec;
  spec.ini_file = existing_file(ini, "scenario file");
  spec.dir = spec.ini_file.parent_path();
  spec.name = spec.dir.filename().string();

  // Boost's INI reader only knows whole-line comments: strip `;` comments ourselves.
  std::ifstream in(spec.ini_file);
  std::stringstream cleaned;
  std::string line;
  while (std::getline(in, line)) {
    cleaned << line.substr(0, line.find(';')) << '\n';
  }
  boost::property_tree::ptree tree;
  try {
    boost::property_tree::ini_parser::read_ini(cleaned, tree);
  } catch (const boost::property_tree::ini_parser_error& error) {
    throw core::Error(spec.ini_file.string() + ":" + std::to_string(error.line()) + ": " +
                      error.message());
  }

  bool has_scenario = false;
  for (const auto& [section, keys] : tree) {
    if (keys.empty() && !keys.data().empty()) {
      throw core::Error(spec.ini_file.string() + ": key '" + section +
                        "' is outside of any [section]");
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
      const std::string value = trim(node.data());
      seen.insert(key);
      if (key == "sumocfg") {
        if (value.empty()) {
          throw core::Error(spec.ini_file.string() + ": [scenario] sumocfg is empty");
        }
        spec.sumocfg = existing_file(spec.dir / value, spec.ini_file.string() + ": sumocfg");
      } else if (key == "ego") {
        spec.ego = value;
      } else if (key == "junctions") {
        spec.junctions = split_list(value, ", ");
      } else if (key == "ego_speed_mps") {
        spec.ego_speed_mps = parse_number(value, spec.ini_file, key);
        if (spec.ego_speed_mps < 0.0) {
          throw core::Error(spec.ini_file.string() + ": [scenario] ego_speed_mps must be >= 0");
        }
      } else if (key == "end_s") {
        spec.end_s = parse_number(value, spec.ini_file, key);
        if (spec.end_s <= 0.0) {
          throw core::Error(spec.ini_file.string() + ": [scenario] end_s must be > 0");
        }
      } else if (key == "traffic") {
        spec.traffic = parse_traffic(value, spec.ini_file.string() + ": [scenario] traffic");
      } else {
        throw core::Error(spec.ini_file.string() + ": unknown key '" + key +
                          "' in [scenario] (known: sumocfg, ego, junctions, ego_speed_mps, end_s, "
                          "traffic)");
      }
    }
    if (!seen.contains("sumocfg")) {
      throw core::Error(spec.ini_file.string() + ": [scenario] has no sumocfg");
    }
    if (spec.ego.empty()) {
      throw core::Error(spec.ini_file.string() + ": [scenario] has no ego");
    }
  }
  if (!has_scenario) {
    throw core::Error(spec.ini_file.string() + ": no [scenario] section");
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
