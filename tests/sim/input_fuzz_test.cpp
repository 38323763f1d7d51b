// Fuzz test of the input parsers (issue 13): random mutations of the bundled scenario.ini files,
// of `--set key=value` pairs and of the bundled .net.xml files, thousands of cases, fixed seeds.
// Every case either parses or throws core::Error with a message; nothing else may escape, and
// under the ASan/UBSan pass (tools/test) nothing may crash or read out of bounds. In-process, so
// it runs in the sanitizer pass too; sizes keep it to seconds there.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "crossplan/core/error.hpp"
#include "crossplan/core/rng.hpp"
#include "crossplan/road/build.hpp"
#include "crossplan/road/net.hpp"
#include "crossplan/sim/run_config.hpp"
#include "crossplan/sim/scenario.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;

const char* const kScenarios[] = {"roundabout", "threeway", "fourway", "roundabout_random",
                                  "signal_approach"};

// Text that parsers tend to trip over.
const char* const kTokens[] = {
    "=",    ";",   "#",   "[",    "]",     "\n", "\r\n", "\xef\xbb\xbf", "\xff",
    "\xfe", "nan", "inf", "-inf", "1e309", "-1", "0",    "1e-320",       "9999999999999999999",
    " ",    "\t",  ",",   "\"",   "<",     ">",  "/>",   "&amp;",        "&#0;",
    "\0",   "%s",  "../", "..",   "e;go"};

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

// One random edit: flip a byte, insert a token, delete a run, duplicate a run, or cut the text.
std::string mutate(std::string text, core::Rng& rng) {
  const int edits = 1 + static_cast<int>(rng.below(4));
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = text.empty() ? 0 : rng.below(static_cast<std::uint32_t>(text.size()));
    switch (rng.below(5)) {
      case 0:
        if (!text.empty()) {
          text[at] = static_cast<char>(rng.below(256));
        }
        break;
      case 1: {
        const char* token = kTokens[rng.below(std::size(kTokens))];
        text.insert(at, token[0] == '\0' ? std::string(1, '\0') : std::string(token));
        break;
      }
      case 2:
        text.erase(at, rng.below(40));
        break;
      case 3:
        text.insert(at, text.substr(at, rng.below(80)));
        break;
      default:
        text.resize(at);
        break;
    }
  }
  return text;
}

// Runs `f`; a core::Error (with a message) is a clean refusal, anything else fails the test.
template <class F>
void expect_parses_or_refuses(F&& f, const std::string& what) {
  try {
    f();
  } catch (const core::Error& e) {
    EXPECT_GT(std::string(e.what()).size(), 0u) << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": " << typeid(e).name() << ": " << e.what();
  } catch (...) {
    ADD_FAILURE() << what << ": a non-standard exception";
  }
}

class InputFuzz : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("crossplan_input_fuzz_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* name : kScenarios) {
      fs::copy(fs::path(CROSSPLAN_SOURCE_DIR) / "sumo_scenarios" / name, dir_ / name,
               fs::copy_options::recursive);
    }
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(InputFuzz, ScenarioIniParsesOrRefusesWithAMessage) {
  core::Rng rng(20261217);
  int cases = 0;
  for (const char* name : kScenarios) {
    const fs::path ini = dir_ / name / "scenario.ini";
    const std::string original = read(ini);
    for (int k = 0; k < 300; ++k, ++cases) {
      write(ini, mutate(original, rng));
      expect_parses_or_refuses(
          [&] {
            const ScenarioSpec spec = read_scenario(dir_ / name);
            (void)make_run_config(spec, {});
          },
          std::string(name) + " case " + std::to_string(k));
    }
    write(ini, original);
  }
  EXPECT_EQ(cases, 1500);
}

TEST_F(InputFuzz, SetOverridesParseOrRefuseWithAMessage) {
  core::Rng rng(7);
  const ScenarioSpec spec = read_scenario(dir_ / "roundabout");
  const auto keys = effective_settings(spec, make_run_config(spec, {}), 1);
  for (int k = 0; k < 3000; ++k) {
    const auto& [key, value] = keys[rng.below(static_cast<std::uint32_t>(keys.size()))];
    std::string fuzzed_key = key;
    if (rng.below(4) == 0) {
      fuzzed_key = mutate(fuzzed_key, rng);
    }
    const std::string fuzzed_value = rng.below(2) == 0
                                         ? mutate(value, rng)
                                         : std::string(kTokens[rng.below(std::size(kTokens))]);
    expect_parses_or_refuses(
        [&] {
          (void)make_run_config(spec, {{fuzzed_key, fuzzed_value}});
        },
        "--set " + fuzzed_key + "=" + fuzzed_value);
  }
}

TEST_F(InputFuzz, NetFilesParseOrRefuseWithAMessage) {
  core::Rng rng(42);
  for (const char* name : kScenarios) {
    const fs::path net_file = dir_ / name / (std::string(name) + ".net.xml");
    const std::string original = read(net_file);
    const ScenarioSpec spec = read_scenario(dir_ / name);
    for (int k = 0; k < 400; ++k) {
      write(net_file, mutate(original, rng));
      expect_parses_or_refuses(
          [&] {
            const road::Net net = road::read_net(net_file);
            const auto junctions = spec.junctions.empty()
                                       ? road::default_area(net, ego_route_edges(spec))
                                       : spec.junctions;
            (void)road::build_path_set(net, junctions);
          },
          std::string(name) + " net case " + std::to_string(k));
    }
    write(net_file, original);
  }
}

}  // namespace
}  // namespace crossplan::sim
