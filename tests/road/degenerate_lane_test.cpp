// Zero-length lane shapes (all points equal): SUMO loads and runs such a net, so the path set must
// be built from it too; where no path can be made, the error names the lanes and the file.
#include <gtest/gtest.h>

#include "crossplan/core/error.hpp"
#include "crossplan/core/file.hpp"
#include "crossplan/road/build.hpp"
#include "support/checks.hpp"
#include "support/nets.hpp"
#include "support/path_set_checks.hpp"

namespace crossplan::road {
namespace {

using testing::conflicts_between;
using testing::find_path;
using testing::source_dir;
using testing::TempDir;

// The threeway net with the shapes of the given lanes replaced by one repeated point.
std::filesystem::path threeway_with_point_lanes(const TempDir& dir,
                                                const std::vector<std::string>& lane_ids) {
  std::string text = core::read_file(source_dir() / "sumo_scenarios/threeway/threeway.net.xml");
  for (const std::string& id : lane_ids) {
    const std::size_t lane = text.find("<lane id=\"" + id + "\"");
    EXPECT_NE(lane, std::string::npos) << id;
    const std::size_t shape = text.find("shape=\"", lane) + 7;
    const std::size_t end = text.find('"', shape);
    text.replace(shape, end - shape, "3.20,0.96 3.20,0.96");
  }
  return dir.write("threeway.net.xml", text);
}

TEST(DegenerateLane, AZeroLengthInternalLaneOverlapsNothingAndThePathsStay) {
  const TempDir dir("degenerate_lane");
  // :C_1_0 is the first internal lane of the major road's left turn E_in -> S_out.
  const Net net = read_net(threeway_with_point_lanes(dir, {":C_1_0"}));
  const PathSet set = build_path_set(net, {"C"});
  EXPECT_EQ(set.paths.size(), 6u);
  const int major_left = find_path(set, "E_in", "S_out");
  const int major_straight = find_path(set, "W_in", "E_out");
  ASSERT_GE(major_left, 0);
  ASSERT_GE(major_straight, 0);
  // The turn still crosses the oncoming straight on its second internal lane, yielding to it.
  const auto crossing = conflicts_between(set, major_left, major_straight);
  ASSERT_EQ(crossing.size(), 1u);
  EXPECT_EQ(crossing.front().kind, ConflictKind::kCross);
  EXPECT_EQ(crossing.front().priority, Priority::kB);
}

TEST(DegenerateLane, APathWithoutLengthIsRefusedNamingItsLanesAndTheFile) {
  const TempDir dir("degenerate_path");
  const auto file = threeway_with_point_lanes(dir, {"E_in_0", ":C_1_0", ":C_6_0", "S_out_0"});
  const Net net = read_net(file);
  try {
    build_path_set(net, {"C"});
    FAIL() << "a path of one point was accepted";
  } catch (const core::Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find("E_in_0, :C_1_0, :C_6_0, S_out_0"), std::string::npos) << message;
    EXPECT_NE(message.find("no length"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace crossplan::road
