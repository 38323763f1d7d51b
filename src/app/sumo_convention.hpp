#pragma once
// SUMO's batch calling convention (issue 10; README § Sweeps): sumo-tools' runSeeds.py and
// users' scripts written for `sumo` call `APP -c CFG --seed N --output-prefix P`. crossplan takes
// that form as `crossplan run CFG --seed N --out <P>crossplan`, CFG being a scenario.ini or a
// scenario directory; any other options are passed on to `crossplan run`.

#include <string>
#include <vector>

namespace crossplan::app {

// Whether argv[1] starts SUMO's form ("-c" or "--configuration-file").
bool is_sumo_convention(const std::string& first_argument);

// The `crossplan run` arguments for SUMO's form (`args`: everything after the program name).
// core::Error when CFG is missing, or is a .sumocfg (crossplan needs to know the ego: give a
// scenario.ini that names it).
std::vector<std::string> run_arguments_from_sumo_convention(const std::vector<std::string>& args);

}  // namespace crossplan::app
