#include "sumo_connection.hpp"

#include <cmath>

#include "command_line.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/core/text.hpp"

namespace crossplan::app {

namespace po = boost::program_options;

void add_sumo_connection_options(po::options_description& options, SumoConnectionArgs& args) {
  options.add_options()(
      "world", po::value(&args.world)->default_value(args.world),
      "how SUMO is reached: libsumo (embedded) or libtraci (a sumo process over TraCI)")(
      "gui", "watch the run in sumo-gui with the planner's view drawn (libtraci; needs a display)")(
      "delay", given_number("delay", args.delay_ms, 0, 3600000),
      "with --gui: sumo-gui's delay per step (ms; 0 = as fast as possible)")(
      "quit-on-end", "with --gui: close the sumo-gui window when the run ends")(
      "screenshots", po::value(&args.screenshot_dir),
      "with --gui (or an attached sumo-gui): save the view once per planning period as "
      "DIR/plan_NNNN.png")(
      "traci-port", given_number("traci-port", args.traci_port, 1, 65535),
      "attach to a SUMO already running with --remote-port P --num-clients N (another program "
      "starts and steps it too)")("traci-host",
                                  po::value(&args.traci_host)->default_value(args.traci_host),
                                  "with --traci-port: the host SUMO runs on")(
      "client-order", number("client-order", args.client_order, 1, 1000),
      "with --traci-port: this client's order among SUMO's clients (SUMO's setOrder)")(
      "traci-timeout", number("traci-timeout", args.traci_timeout_s, 0.001, 3600.0),
      "with --traci-port: how long to try to reach SUMO (s)");
}

namespace {

bool given(const po::variables_map& vm, const char* name) {
  return vm.count(name) > 0 && !vm[name].defaulted();
}

void require_with(const po::variables_map& vm, const char* option, const char* needed) {
  if (given(vm, option)) {
    throw core::Error(std::string("--") + option + " needs " + needed);
  }
}

// The sumo-gui options of --gui: start at once; --delay; close the window only if asked; a fixed
// window size for --screenshots (a window manager's default may be tiny, e.g. under xvfb-run).
std::vector<std::string> gui_args(const po::variables_map& vm, const SumoConnectionArgs& args) {
  std::vector<std::string> extra = {"--start"};
  if (vm.count("screenshots") > 0) {
    extra.insert(extra.end(), {"--window-size", "1000,800"});
  }
  if (vm.count("quit-on-end") > 0) {
    extra.emplace_back("--quit-on-end");
  }
  if (vm.count("delay") > 0) {
    if (args.delay_ms < 0) {
      throw core::Error("--delay " + std::to_string(args.delay_ms) + ": must be >= 0 (ms)");
    }
    extra.emplace_back("--delay");
    extra.push_back(std::to_string(args.delay_ms));
  }
  return extra;
}

std::optional<sumo::TraciAttach> attach_from(const po::variables_map& vm,
                                             const SumoConnectionArgs& args) {
  if (!given(vm, "traci-port")) {
    require_with(vm, "client-order", "--traci-port");
    require_with(vm, "traci-timeout", "--traci-port");
    require_with(vm, "traci-host", "--traci-port");
    return std::nullopt;
  }
  if (args.traci_port < 1 || args.traci_port > 65535) {
    throw core::Error("--traci-port " + std::to_string(args.traci_port) + ": expected 1..65535");
  }
  if (args.client_order < 1) {
    throw core::Error("--client-order " + std::to_string(args.client_order) + ": must be >= 1");
  }
  if (!std::isfinite(args.traci_timeout_s) || args.traci_timeout_s <= 0.0) {
    throw core::Error("--traci-timeout " + core::format_double(args.traci_timeout_s) +
                      ": must be > 0 (s)");
  }
  return sumo::TraciAttach{args.traci_host, args.traci_port, args.client_order,
                           args.traci_timeout_s};
}

}  // namespace

SumoConnection sumo_connection_from(const po::variables_map& vm, const SumoConnectionArgs& args,
                                    const char* display) {
  if (args.world != "libsumo" && args.world != "libtraci") {
    throw core::Error("--world " + args.world + ": expected libsumo or libtraci");
  }
  SumoConnection c;
  c.attach = attach_from(vm, args);
  const bool gui = vm.count("gui") > 0;
  const bool remote = gui || c.attach || args.world == "libtraci";
  if (remote && given(vm, "world") && args.world == "libsumo") {
    throw core::Error(std::string(gui ? "--gui" : "--traci-port") +
                      " needs --world libtraci (embedded libsumo has no GUI and no TraCI port)");
  }
  if (gui && c.attach) {
    throw core::Error(
        "--gui starts its own sumo-gui; --traci-port attaches to a SUMO someone else started "
        "(start that one as sumo-gui to watch it): give one of them");
  }
  if (gui) {
    if (display == nullptr || *display == '\0') {
      throw core::Error(
          "--gui needs a display, and DISPLAY is not set: run without --gui, or under a virtual "
          "display: xvfb-run -a crossplan run ... --gui");
    }
    c.sumo_binary = "sumo-gui";
    c.sumo_extra_args = gui_args(vm, args);
    c.gui_stays_open = vm.count("quit-on-end") == 0;
  } else {
    require_with(vm, "delay", "--gui");
    require_with(vm, "quit-on-end", "--gui");
    if (!c.attach) {
      require_with(vm, "screenshots", "--gui (or --traci-port to a sumo-gui)");
    }
  }
  c.screenshot_dir = args.screenshot_dir;
  c.world = remote ? sumo::make_libtraci_world() : sumo::make_libsumo_world();
  return c;
}

}  // namespace crossplan::app
