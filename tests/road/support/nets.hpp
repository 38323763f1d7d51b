#pragma once
// Test helpers for road: nets generated in a temporary directory with netconvert, and the path
// set's lookups by (from edge, to edge).

#include <filesystem>
#include <string>
#include <vector>

#include "crossplan/road/path_set.hpp"

namespace crossplan::road::testing {

// A fresh temporary directory, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& name);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& file, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

// Writes nodes/edges XML into dir and runs netconvert (with extra_options); returns the net file.
// Throws std::runtime_error with netconvert's output if it fails.
std::filesystem::path netconvert(const TempDir& dir, const std::string& nodes_xml,
                                 const std::string& edges_xml, const std::string& extra_options);

// A 4-arm single-lane cross: centre C at (0, 0) of the given junction type, arms N E S W 100 m
// long, edges <arm>C (towards C) and C<arm>; W-E is the major road (priority 2).
std::string cross_nodes(const std::string& centre_type);
std::string cross_edges();

// The index of the path from_edge -> to_edge (exactly one expected), or -1.
int find_path(const PathSet& set, const std::string& from_edge, const std::string& to_edge);

// The conflicts between paths i and j (either order), with a/b swapped so that `a` is i.
std::vector<Conflict> conflicts_between(const PathSet& set, int i, int j);

std::filesystem::path source_dir();
std::filesystem::path shared_dir();

}  // namespace crossplan::road::testing
