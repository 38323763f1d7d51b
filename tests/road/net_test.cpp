#include "crossplan/road/net.hpp"

#include <gtest/gtest.h>

#include "crossplan/core/error.hpp"
#include "crossplan/core/file.hpp"
#include "support/nets.hpp"

namespace crossplan::road {
namespace {

using testing::source_dir;
using testing::TempDir;

std::string error_of(const std::filesystem::path& file) {
  try {
    read_net(file);
  } catch (const core::Error& error) {
    return error.what();
  }
  return "";
}

TEST(Request, BitsReadRightToLeft) {
  EXPECT_TRUE(Request::bit("100", 2));
  EXPECT_FALSE(Request::bit("100", 0));
  EXPECT_TRUE(Request::bit("001", 0));
  EXPECT_FALSE(Request::bit("001", 3));
  EXPECT_FALSE(Request::bit("001", -1));
}

TEST(ReadNet, BundledRoundabout) {
  const Net net = read_net(source_dir() / "sumo_scenarios/roundabout/roundabout.net.xml");
  const Junction& rw = net.junction("rW");
  EXPECT_EQ(rw.type, "priority");
  EXPECT_EQ(rw.inc_lanes, (std::vector<std::string>{"ring_NW_0", "W_in_0"}));
  ASSERT_EQ(rw.requests.size(), 3u);
  EXPECT_EQ(rw.requests[2].response, "010");
  // Link indices: incLanes order, then the lane's connections; they agree with intLanes.
  ASSERT_EQ(rw.links.size(), 3u);
  for (size_t k = 0; k < rw.links.size(); ++k) {
    const Connection& c = net.connections[static_cast<size_t>(rw.links[k])];
    EXPECT_EQ(c.link_index, static_cast<int>(k));
    EXPECT_EQ(c.via, rw.int_lanes[k]);
  }
  const Connection& entry = net.connections[static_cast<size_t>(rw.links[2])];
  EXPECT_EQ(entry.from_edge, "W_in");
  EXPECT_EQ(entry.to_edge, "ring_WS");
  EXPECT_EQ(entry.state, 'm');
  EXPECT_EQ(entry.dir, 'r');
  ASSERT_EQ(net.roundabouts.size(), 1u);
  EXPECT_EQ(net.roundabouts[0].nodes.size(), 4u);
  EXPECT_NE(net.roundabout_of("rS"), nullptr);
  EXPECT_EQ(net.roundabout_of("aS"), nullptr);
  const Lane& lane = net.lane(":rW_2_0");
  EXPECT_EQ(lane.edge, ":rW_2");
  EXPECT_EQ(net.edge(":rW_2").function, "internal");
  EXPECT_GE(lane.shape.size(), 2u);
  EXPECT_GT(lane.length_m, 0.0);
  EXPECT_TRUE(lane.allows(kPassenger));
}

TEST(ReadNet, LinkIndicesMatchInternalLanesOnBologna) {
  const auto file = testing::shared_dir() / "real_scenarios/bologna_acosta/acosta_buslanes.net.xml";
  if (!std::filesystem::exists(file)) {
    GTEST_SKIP() << "shared Bologna scenario not found at " << file << " (needs ../shared)";
  }
  const Net net = read_net(file);
  // Where a junction's internal lanes are one per link, link k's via is intLanes[k] (SUMO's
  // numbering); this checks our incLanes-order numbering on a real net.
  int checked = 0;
  for (const Junction& junction : net.junctions) {
    if (junction.type == "internal" || junction.links.size() != junction.int_lanes.size() ||
        junction.requests.size() != junction.links.size()) {
      continue;
    }
    for (size_t k = 0; k < junction.links.size(); ++k) {
      const Connection& c = net.connections[static_cast<size_t>(junction.links[k])];
      if (c.via.empty() ||
          net.lane_connections[static_cast<size_t>(net.lane_index.at(c.via))].size() != 1) {
        continue;
      }
      const auto& next = net.connections[static_cast<size_t>(
          net.lane_connections[static_cast<size_t>(net.lane_index.at(c.via))][0])];
      if (!next.via.empty()) {
        continue;  // split at an internal junction: intLanes names the second part
      }
      EXPECT_EQ(c.via, junction.int_lanes[k]) << junction.id << " link " << k;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(ReadNet, ErrorsNameTheFileAndElement) {
  TempDir dir("read_net_errors");
  EXPECT_NE(error_of(dir.path() / "missing.net.xml").find("missing.net.xml"), std::string::npos);
  dir.write("broken.net.xml", "<net><edge id=\"a\"></net>");
  EXPECT_NE(error_of(dir.path() / "broken.net.xml").find("malformed XML"), std::string::npos);
  dir.write("other.xml", "<routes/>");
  EXPECT_NE(error_of(dir.path() / "other.xml").find("no <net>"), std::string::npos);
  dir.write("shape.net.xml",
            "<net><edge id=\"e\" from=\"a\" to=\"b\"><lane id=\"e_0\" index=\"0\" speed=\"10\" "
            "length=\"5\" shape=\"0,0 5;0\"/></edge></net>");
  const std::string shape = error_of(dir.path() / "shape.net.xml");
  EXPECT_NE(shape.find("e_0"), std::string::npos) << shape;
  EXPECT_NE(shape.find("shape"), std::string::npos) << shape;
  dir.write("speed.net.xml",
            "<net><edge id=\"e\" from=\"a\" to=\"b\"><lane id=\"e_0\" index=\"0\" speed=\"fast\" "
            "length=\"5\" shape=\"0,0 5,0\"/></edge></net>");
  EXPECT_NE(error_of(dir.path() / "speed.net.xml").find("speed"), std::string::npos);
  dir.write("connection.net.xml",
            "<net><edge id=\"e\" from=\"a\" to=\"b\"><lane id=\"e_0\" index=\"0\" speed=\"10\" "
            "length=\"5\" shape=\"0,0 5,0\"/></edge>"
            "<connection from=\"e\" to=\"nowhere\" fromLane=\"0\" toLane=\"0\"/></net>");
  EXPECT_NE(error_of(dir.path() / "connection.net.xml").find("e->nowhere"), std::string::npos)
      << error_of(dir.path() / "connection.net.xml");
  const Net net = read_net(source_dir() / "sumo_scenarios/threeway/threeway.net.xml");
  try {
    net.junction("Q9");
    FAIL() << "no error for an unknown junction";
  } catch (const core::Error& error) {
    EXPECT_NE(std::string(error.what()).find("'Q9'"), std::string::npos);
  }
}

// Issue 13 item 7: a <request> with fewer bits than the junction's links is refused naming the
// junction (it used to turn conflict priorities into "none"); absurd coordinates are refused.
TEST(ReadNet, InconsistentRequestsAndHugeCoordinatesAreRefused) {
  const std::string good =
      core::read_file(source_dir() / "sumo_scenarios/threeway/threeway.net.xml");
  const std::size_t at = good.find("<request index=\"0\" response=\"");
  ASSERT_NE(at, std::string::npos);
  const std::size_t bits = at + std::string("<request index=\"0\" response=\"").size();
  TempDir dir("read_net_requests");
  dir.write("short.net.xml", good.substr(0, bits) + good.substr(bits + 1));  // one bit less
  const std::string message = error_of(dir.path() / "short.net.xml");
  EXPECT_NE(message.find("<junction C>"), std::string::npos) << message;
  EXPECT_NE(message.find("short.net.xml"), std::string::npos) << message;
  EXPECT_EQ(error_of(source_dir() / "sumo_scenarios/threeway/threeway.net.xml"), "");

  EXPECT_NE(error_of(dir.path()).find("is a directory"), std::string::npos) << error_of(dir.path());
  dir.write("huge.net.xml",
            "<net><edge id=\"e\" from=\"a\" to=\"b\"><lane id=\"e_0\" index=\"0\" speed=\"10\" "
            "length=\"5\" shape=\"0,0 1e300,0\"/></edge></net>");
  const std::string huge = error_of(dir.path() / "huge.net.xml");
  EXPECT_NE(huge.find("e_0"), std::string::npos) << huge;
  EXPECT_NE(huge.find("1e300"), std::string::npos) << huge;
}

}  // namespace
}  // namespace crossplan::road
