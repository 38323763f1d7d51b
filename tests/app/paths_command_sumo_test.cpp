// `crossplan paths` end to end (label sumo: it starts the crossplan binary, which loads libsumo):
// runs CROSSPLAN_BINARY_DIR/crossplan on the bundled scenarios and on the shared Bologna net.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace {

struct Result {
  int status = -1;
  std::string out;  // stdout and stderr
};

Result crossplan(const std::string& args) {
  const std::string command = "cd '" + std::string(CROSSPLAN_SOURCE_DIR) + "' && '" +
                              std::string(CROSSPLAN_BINARY_DIR) + "/crossplan' " + args + " 2>&1";
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    return result;
  }
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    result.out.append(buffer.data(), n);
  }
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

TEST(PathsCommand, RoundaboutJson) {
  const Result r = crossplan("paths sumo_scenarios/roundabout --format json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto json = nlohmann::json::parse(r.out);
  ASSERT_EQ(json.at("paths").size(), 16u);
  std::set<std::string> ids;
  for (const auto& path : json.at("paths")) {
    ids.insert(path.at("id").get<std::string>());
    const auto& points = path.at("points");
    ASSERT_GE(points.size(), 2u);
    // Points every metre along the path (chords of a curve are a little shorter).
    for (size_t i = 1; i + 1 < points.size(); ++i) {
      const double dx = points[i][0].get<double>() - points[i - 1][0].get<double>();
      const double dy = points[i][1].get<double>() - points[i - 1][1].get<double>();
      EXPECT_NEAR(std::hypot(dx, dy), 1.0, 0.01);
    }
    EXPECT_NEAR(static_cast<double>(points.size() - 1),
                std::ceil(path.at("length_m").get<double>()), 1.0);
    EXPECT_GT(path.at("speed_limit_mps").get<double>(), 0.0);
    EXPECT_EQ(path.at("lanes").front().get<std::string>().rfind(
                  path.at("from_edge").get<std::string>(), 0),
              0u);
  }
  ASSERT_TRUE(ids.contains("S_in_0>N_out_0"));
  // The scenario's ego path yields where it enters the ring (its area starts at 50 m) and has
  // priority over the entries it passes on the ring.
  int yields = 0;
  int priorities = 0;
  for (const auto& c : json.at("conflicts")) {
    ASSERT_TRUE(ids.contains(c.at("a").get<std::string>()));
    ASSERT_TRUE(ids.contains(c.at("b").get<std::string>()));
    const std::string kind = c.at("kind");
    ASSERT_TRUE(kind == "cross" || kind == "merge" || kind == "share") << kind;
    if (kind != "merge") {
      continue;
    }
    const bool ego_a = c.at("a") == "S_in_0>N_out_0";
    const bool ego_b = c.at("b") == "S_in_0>N_out_0";
    if (!ego_a && !ego_b) {
      continue;
    }
    const double ego_from = ego_a ? c.at("a_from_m").get<double>() : c.at("b_from_m").get<double>();
    const std::string ego_side = ego_a ? "a" : "b";
    if (ego_from < 58.0) {
      EXPECT_NE(c.at("priority"), ego_side) << c.dump();
      EXPECT_NE(c.at("priority"), "none") << c.dump();
      ++yields;
    } else {
      EXPECT_EQ(c.at("priority"), ego_side) << c.dump();
      ++priorities;
    }
  }
  EXPECT_GT(yields, 0);
  EXPECT_GT(priorities, 0);
}

TEST(PathsCommand, ThreewayTextAndCsv) {
  const Result text = crossplan("paths sumo_scenarios/threeway");
  ASSERT_EQ(text.status, 0) << text.out;
  EXPECT_NE(text.out.find("area C: 6 paths"), std::string::npos) << text.out;
  const Result csv = crossplan("paths sumo_scenarios/threeway --format csv");
  ASSERT_EQ(csv.status, 0) << csv.out;
  EXPECT_EQ(csv.out.rfind("path,p_m,x_m,y_m,heading_rad,curvature_1pm\n", 0), 0u);
}

TEST(PathsCommand, BadInput) {
  const Result bare = crossplan("paths sumo_scenarios/threeway/threeway.net.xml");
  EXPECT_EQ(bare.status, 2);
  EXPECT_NE(bare.out.find("bare net"), std::string::npos) << bare.out;
  const Result unknown =
      crossplan("paths sumo_scenarios/threeway/threeway.net.xml --junctions C,Q");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.out.find("unknown junction 'Q'"), std::string::npos) << unknown.out;
  const Result missing = crossplan("paths no/such/dir.net.xml --junctions C");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("no/such/dir.net.xml"), std::string::npos) << missing.out;
  const Result format = crossplan("paths sumo_scenarios/threeway --format yaml");
  EXPECT_EQ(format.status, 2);
}

TEST(PathsCommand, Bologna) {
  const std::filesystem::path net = std::filesystem::path(CROSSPLAN_SHARED_DIR) /
                                    "real_scenarios/bologna_acosta/acosta_buslanes.net.xml";
  if (!std::filesystem::exists(net)) {
    GTEST_SKIP() << "shared Bologna scenario not found at " << net << " (needs ../shared)";
  }
  const Result r = crossplan("paths '" + net.string() +
                             "' --junctions 20a,20b,20c,39,39a,40,41,42 --format json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto json = nlohmann::json::parse(r.out);
  std::set<std::string> entries;
  for (const auto& path : json.at("paths")) {
    entries.insert(path.at("from_edge").get<std::string>());
    // 77[0] is a bus lane (allow="bus"): its paths are for buses only, every other's for all.
    EXPECT_EQ(path.at("vclasses").get<std::string>(),
              path.at("from_edge") == "77[0]" ? "bus" : "all")
        << path.at("id");
  }
  EXPECT_EQ(entries, (std::set<std::string>{"127", "56b", "59", "77[0]"}));
}

}  // namespace
