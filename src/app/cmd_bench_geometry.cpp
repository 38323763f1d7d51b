// `crossplan bench-geometry [--runs R] [--queries N] [--net FILE --junctions IDS]`: speed of
// geometry::Path (issue 2): projections ε(x, y) per second and evaluations φ/ψ/κ per second, the
// median of R runs. Default path: 50 m straight, 3/4 of a 21.6 m-radius ring (SUMO-like 4 m
// chords), 10 m straight; queries within 10 m of it (where observed vehicles are).
#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "command.hpp"
#include "command_line.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/core/rng.hpp"
#include "crossplan/geometry/path.hpp"
#include "crossplan/road/build.hpp"

namespace crossplan::app {
namespace {

namespace po = boost::program_options;
using core::Vec2;

geometry::Path synthetic_path() {
  std::vector<Vec2> points{{-50.0, -21.6}, {0.0, -21.6}};
  const double radius = 21.6;
  const int chords = static_cast<int>(std::ceil(1.5 * std::numbers::pi * radius / 4.0));
  for (int i = 1; i <= chords; ++i) {
    const double a = -0.5 * std::numbers::pi + 1.5 * std::numbers::pi * i / chords;
    points.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  points.emplace_back(-radius, -10.0);  // the 3/4 turn ends at (-21.6, 0) heading south
  return geometry::Path(points);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

int run_bench_geometry(const std::vector<std::string>& args) {
  po::options_description options("crossplan bench-geometry [options]");
  int runs = 5;
  int queries = 200000;
  std::string net_file;
  std::string junctions;
  options.add_options()("help,h", "this help")("runs", number("runs", runs, 1, 10000),
                                               "repetitions (the median is reported)")(
      "queries", number("queries", queries, 1, 100000000), "queries per run and path")(
      "net", po::value(&net_file), "use the paths of this .net.xml instead of the synthetic one")(
      "junctions", po::value(&junctions), "the area in --net (comma-separated junction ids)");
  const po::variables_map vm = parse_command_line(args, options, nullptr);
  if (vm.count("help")) {
    std::cout << options;
    return 0;
  }
  std::vector<geometry::Path> paths;
  if (net_file.empty()) {
    paths.push_back(synthetic_path());
  } else {
    if (junctions.empty()) {
      throw core::Error("--net needs --junctions");
    }
    std::vector<std::string> ids;
    size_t start = 0;
    while (start <= junctions.size()) {
      const size_t comma = std::min(junctions.find(',', start), junctions.size());
      if (comma > start) {
        ids.push_back(junctions.substr(start, comma - start));
      }
      start = comma + 1;
    }
    for (const road::RoadPath& path : road::build_path_set(road::read_net(net_file), ids).paths) {
      paths.push_back(path.centreline);
    }
  }

  core::Rng rng(12345);
  std::vector<double> project_rates;
  std::vector<double> eval_rates;
  double checksum = 0.0;
  double mean_length = 0.0;
  for (const auto& path : paths) {
    mean_length += path.length() / static_cast<double>(paths.size());
  }
  for (int run = 0; run < runs; ++run) {
    double project_s = 0.0;
    double eval_s = 0.0;
    for (const geometry::Path& path : paths) {
      std::vector<Vec2> points(static_cast<size_t>(queries));
      std::vector<double> ps(static_cast<size_t>(queries));
      for (size_t i = 0; i < points.size(); ++i) {
        ps[i] = rng.uniform(0.0, path.length());
        const Vec2 t = path.heading(ps[i]);
        points[i] = path.position(ps[i]) + rng.uniform(-10.0, 10.0) * Vec2(-t.y(), t.x());
      }
      auto t0 = std::chrono::steady_clock::now();
      for (const Vec2& q : points) {
        checksum += path.project(q).p_m;
      }
      auto t1 = std::chrono::steady_clock::now();
      for (const double p : ps) {
        checksum += path.position(p).x() + path.heading(p).y() + path.curvature(p);
      }
      auto t2 = std::chrono::steady_clock::now();
      project_s += std::chrono::duration<double>(t1 - t0).count();
      eval_s += std::chrono::duration<double>(t2 - t1).count();
    }
    const double total = static_cast<double>(queries) * static_cast<double>(paths.size());
    project_rates.push_back(total / project_s);
    eval_rates.push_back(total / eval_s);
  }
  std::printf("paths: %zu (mean length %.1f m), %d queries per path, %d runs\n", paths.size(),
              mean_length, queries, runs);
  std::printf("project (ε):                 median %.3g /s  (min %.3g, max %.3g)\n",
              median(project_rates), *std::min_element(project_rates.begin(), project_rates.end()),
              *std::max_element(project_rates.begin(), project_rates.end()));
  std::printf("position+heading+curvature:  median %.3g /s  (min %.3g, max %.3g)\n",
              median(eval_rates), *std::min_element(eval_rates.begin(), eval_rates.end()),
              *std::max_element(eval_rates.begin(), eval_rates.end()));
  std::printf("(checksum %.6g)\n", checksum);
  return 0;
}

const CommandRegistration kRegistration("bench-geometry",
                                        "benchmark Path projection and evaluation speed",
                                        run_bench_geometry);

}  // namespace
}  // namespace crossplan::app
