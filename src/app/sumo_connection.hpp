#pragma once
// How `crossplan run` reaches SUMO (README § Watching and co-simulating): the command-line options
// --world, --gui, --delay, --quit-on-end, --screenshots, --traci-port, --traci-host,
// --client-order and --traci-timeout, checked together, and the World they give. One definition of
// these options and of their errors (e.g. --gui without a display).

#include <boost/program_options.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "crossplan/sumo/world.hpp"

namespace crossplan::app {

// The raw option values (filled by boost::program_options).
struct SumoConnectionArgs {
  std::string world = "libsumo";
  int delay_ms = 0;
  int traci_port = 0;
  std::string traci_host = "localhost";
  int client_order = 1;
  double traci_timeout_s = 10.0;
  std::string screenshot_dir;
};

// Adds the options above to `options`, storing into `args`.
void add_sumo_connection_options(boost::program_options::options_description& options,
                                 SumoConnectionArgs& args);

struct SumoConnection {
  std::unique_ptr<sumo::World> world;
  std::string sumo_binary = "sumo";          // for a World that starts SUMO
  std::vector<std::string> sumo_extra_args;  // e.g. sumo-gui's --start, --delay
  std::optional<sumo::TraciAttach> attach;   // --traci-port: someone else's SUMO
  std::string screenshot_dir;                // --screenshots: sumo-gui's view per period
  // --gui without --quit-on-end: the window stays open after the run, and the World's close()
  // (so `crossplan run`) returns only when it is closed (libtraci waits for the SUMO it started).
  bool gui_stays_open = false;
};

// Checks the combination (core::Error naming the option at fault: --gui without DISPLAY,
// --delay without --gui, --client-order without --traci-port, ...) and makes the World.
// `display` is the DISPLAY environment variable (nullptr or empty: none).
SumoConnection sumo_connection_from(const boost::program_options::variables_map& vm,
                                    const SumoConnectionArgs& args, const char* display);

}  // namespace crossplan::app
