#include "nets.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>

namespace crossplan::road::testing {

namespace fs = std::filesystem;

TempDir::TempDir(const std::string& name) {
  std::random_device device;
  path_ = fs::temp_directory_path() /
          ("crossplan_road_" + name + "_" + std::to_string(device() % 1000000));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

fs::path TempDir::write(const std::string& file, const std::string& text) const {
  const fs::path out = path_ / file;
  std::ofstream(out) << text;
  return out;
}

fs::path netconvert(const TempDir& dir, const std::string& nodes_xml, const std::string& edges_xml,
                    const std::string& extra_options) {
  const fs::path nodes = dir.write("t.nod.xml", nodes_xml);
  const fs::path edges = dir.write("t.edg.xml", edges_xml);
  const fs::path net = dir.path() / "t.net.xml";
  const std::string command = "SUMO_HOME=/usr/share/sumo netconvert --no-warnings true -n '" +
                              nodes.string() + "' -e '" + edges.string() + "' -o '" + net.string() +
                              "' " + extra_options + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    throw std::runtime_error("cannot run netconvert");
  }
  std::string output;
  std::array<char, 512> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) {
    output += buffer.data();
  }
  if (pclose(pipe) != 0 || !fs::exists(net)) {
    throw std::runtime_error("netconvert failed: " + command + "\n" + output);
  }
  return net;
}

std::string cross_nodes(const std::string& centre_type) {
  return "<nodes>\n"
         "  <node id=\"C\" x=\"0\" y=\"0\" type=\"" +
         centre_type +
         "\"/>\n"
         "  <node id=\"N\" x=\"0\" y=\"100\" type=\"dead_end\"/>\n"
         "  <node id=\"S\" x=\"0\" y=\"-100\" type=\"dead_end\"/>\n"
         "  <node id=\"E\" x=\"100\" y=\"0\" type=\"dead_end\"/>\n"
         "  <node id=\"W\" x=\"-100\" y=\"0\" type=\"dead_end\"/>\n"
         "</nodes>\n";
}

std::string cross_edges() {
  std::string xml = "<edges>\n";
  for (const char* arm : {"N", "E", "S", "W"}) {
    const std::string a = arm;
    const std::string priority = (a == "E" || a == "W") ? "2" : "1";
    xml += "  <edge id=\"" + a + "C\" from=\"" + a + "\" to=\"C\" priority=\"" + priority +
           "\" numLanes=\"1\" speed=\"13.89\"/>\n";
    xml += "  <edge id=\"C" + a + "\" from=\"C\" to=\"" + a + "\" priority=\"" + priority +
           "\" numLanes=\"1\" speed=\"13.89\"/>\n";
  }
  return xml + "</edges>\n";
}

int find_path(const PathSet& set, const std::string& from_edge, const std::string& to_edge) {
  int found = -1;
  for (size_t i = 0; i < set.paths.size(); ++i) {
    if (set.paths[i].from_edge == from_edge && set.paths[i].to_edge == to_edge) {
      if (found >= 0) {
        return -2;  // not unique
      }
      found = static_cast<int>(i);
    }
  }
  return found;
}

std::vector<Conflict> conflicts_between(const PathSet& set, int i, int j) {
  std::vector<Conflict> out;
  for (Conflict c : set.conflicts) {
    if (c.a == i && c.b == j) {
      out.push_back(c);
    } else if (c.a == j && c.b == i) {
      std::swap(c.a, c.b);
      std::swap(c.a_from_m, c.b_from_m);
      std::swap(c.a_to_m, c.b_to_m);
      if (c.priority != Priority::kNone) {
        c.priority = c.priority == Priority::kA ? Priority::kB : Priority::kA;
      }
      out.push_back(c);
    }
  }
  return out;
}

fs::path source_dir() {
  return CROSSPLAN_SOURCE_DIR;
}
fs::path shared_dir() {
  return CROSSPLAN_SHARED_DIR;
}

}  // namespace crossplan::road::testing
