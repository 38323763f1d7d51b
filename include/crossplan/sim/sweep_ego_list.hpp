#pragma once
// `crossplan sweep --ego-list FILE` (issue 10; README § Sweeps): a sweep over SUMO configurations
// and their egos instead of scenario directories. One case per line, `SUMOCFG EGO [JUNCTIONS]`
// separated by blanks (JUNCTIONS comma-separated, as `crossplan run --junctions` takes them); a
// field in double quotes may hold blanks ("my runs/run.sumocfg"); a relative SUMOCFG is relative
// to FILE's directory; '#' outside quotes starts a comment; blank lines are skipped.

#include <filesystem>
#include <vector>

#include "crossplan/sim/sweep.hpp"

namespace crossplan::sim {

// The cases of `file` in file order (sumocfg absolute and lexically normal). core::Error naming
// FILE:LINE for a line without 2 or 3 fields, a SUMOCFG that is not a file, an empty or repeated
// junction id, or a case given twice; naming FILE if it cannot be read or holds no case.
std::vector<EgoCase> read_ego_list(const std::filesystem::path& file);

}  // namespace crossplan::sim
