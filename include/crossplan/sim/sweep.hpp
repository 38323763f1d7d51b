#pragma once
// A sweep's plan (issue 10; README § Sweeps): the cross product of grid axes (each a setting key
// with its values, or the scenario) times the seeds, in a fixed order, and its disjoint shards.
// Pure data: running the plan is app/cmd_sweep.cpp's job.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace crossplan::sim {

// One swept setting: `key` as `crossplan run --set` takes it (planner.horizon, model.r_crash, ...)
// and its values, in the order given.
struct GridAxis {
  std::string key;
  std::vector<std::string> values;
};

// "A,B,C" -> {"A", "B", "C"} (blanks trimmed); core::Error naming `what` if an item is empty or
// repeats.
std::vector<std::string> parse_list(std::string_view text, const std::string& what);

// "KEY=V1,V2,..." -> GridAxis; core::Error naming the text if the key or a value is empty, a
// value repeats, or there is no '='.
GridAxis parse_grid_axis(std::string_view text);

// "1,2,5" -> {1, 2, 5}; core::Error on an empty list, a repeated seed or a non-integer.
std::vector<std::uint64_t> parse_seed_list(std::string_view text);

// A scenario given as a SUMO configuration and its ego (`crossplan run --sumocfg F --ego E
// [--junctions J]`), one line of a `crossplan sweep --ego-list` file (sim/sweep_ego_list.hpp).
struct EgoCase {
  std::string sumocfg;    // absolute, lexically normal
  std::string ego;        // the ego vehicle's id
  std::string junctions;  // the area's junction ids, comma-separated as given; "" = the default
  bool operator==(const EgoCase&) const = default;
};

// What names the case in results.csv's `scenario` column and in run ids: "<sumocfg stem>-<ego>"
// (and "-<junctions>" when given), '/' replaced by '_'. Where two cases of a sweep have the same
// label (the same stem and ego in other directories), expand_sweep prefixes the sumocfg's
// directory names, as many as it takes: "acosta_run-ego1" beside "wildau_run-ego1".
std::string ego_case_label(const EgoCase& c);

// The results.csv columns of an ego case, after `scenario` (their values: sumocfg, ego, junctions).
const std::vector<std::string>& ego_case_columns();

// One run of a sweep: its scenario, the value of every grid key (in axis order) and its seed.
struct SweepRun {
  std::string id;        // unique within the sweep, usable as a directory name (see run_id)
  std::string scenario;  // a scenario directory, or the ego case's label
  std::vector<std::pair<std::string, std::string>> settings;
  std::uint64_t seed = 0;
  std::optional<EgoCase> ego_case;  // set for the runs of an --ego-list sweep
};

// "<scenario name>__<key>=<value>__...__seed<S>" (the scenario name: the directory's name; where
// two scenarios of a sweep share it, expand_sweep prefixes their parent directories' names, as
// in "a_roundabout"), every character outside [A-Za-z0-9._=+-]
// replaced by '_' (so the id never needs quoting in CSV and is a valid file name).
std::string run_id(const std::string& scenario,
                   const std::vector<std::pair<std::string, std::string>>& settings,
                   std::uint64_t seed);

// Every combination: scenarios (outermost), then the axes in order, then the seeds (innermost).
// core::Error if there are no scenarios or seeds, two axes share a key, or two runs get the same
// id (e.g. values that differ only in characters run_id replaces).
// With `egos` (an --ego-list sweep; then `scenarios` must be empty) the ego cases take the
// scenarios' place, in list order.
std::vector<SweepRun> expand_sweep(const std::vector<std::string>& scenarios,
                                   const std::vector<GridAxis>& axes,
                                   const std::vector<std::uint64_t>& seeds,
                                   const std::vector<EgoCase>& egos = {});

// What a sweep runs: its scenarios (outermost), grid axes and seeds, and the settings every run
// gets (`crossplan sweep --set`, passed before the swept ones).
struct SweepSpec {
  std::vector<std::string> scenarios;
  std::vector<GridAxis> axes;
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> fixed_sets;  // key=value
  std::vector<EgoCase> egos;            // instead of scenarios: the cases of an --ego-list file
  std::string ego_list;                 // that file (absolute), for the Slurm job's arguments
  std::vector<SweepRun> runs() const { return expand_sweep(scenarios, axes, seeds, egos); }
  std::vector<std::string> grid_keys() const;
  // The results.csv columns between `scenario` and `seed`: ego_case_columns() for an --ego-list
  // sweep, then the grid keys.
  std::vector<std::string> key_columns() const;
};

// --shard I/N: the I-th (1-based) of N parts.
struct Shard {
  int index = 1;
  int count = 1;
};
// "I/N" with 1 <= I <= N; core::Error naming the text otherwise.
Shard parse_shard(std::string_view text);
// The runs of one shard: run k (0-based, in plan order) belongs to shard (k mod N) + 1, so the
// shards are disjoint, their union is the plan, and their sizes differ by at most one.
std::vector<SweepRun> select_shard(const std::vector<SweepRun>& runs, const Shard& shard);

}  // namespace crossplan::sim
