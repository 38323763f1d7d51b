// The table of policies by planner.kind (policy.hpp). Each factory is defined in its own file.
#include "crossplan/sim/policy.hpp"

#include "crossplan/core/error.hpp"

namespace crossplan::sim {

std::unique_ptr<Policy> make_abt_policy(const PolicyContext& context);       // policy_abt.cpp
std::unique_ptr<Policy> make_constant_policy(const PolicyContext& context);  // policy_constant.cpp
std::unique_ptr<Policy> make_sumo_policy(const PolicyContext& context);      // policy_sumo.cpp
std::unique_ptr<Policy> make_gap_policy(const PolicyContext& context);       // policy_gap.cpp

namespace {

struct Entry {
  const char* kind;
  std::unique_ptr<Policy> (*make)(const PolicyContext&);
};

constexpr Entry kPolicies[] = {
    {"abt", make_abt_policy},
    {"constant", make_constant_policy},
    {"sumo", make_sumo_policy},
    {"gap", make_gap_policy},
};

}  // namespace

std::vector<std::string> policy_kinds() {
  std::vector<std::string> kinds;
  for (const auto& e : kPolicies) {
    kinds.emplace_back(e.kind);
  }
  return kinds;
}

void check_policy_kind(const std::string& kind) {
  for (const auto& e : kPolicies) {
    if (kind == e.kind) {
      return;
    }
  }
  std::string known;
  for (const auto& k : policy_kinds()) {
    known += (known.empty() ? "" : " | ") + k;
  }
  throw core::Error("planner.kind: '" + kind + "' is not a planner kind (" + known + ")");
}

std::unique_ptr<Policy> make_policy(const std::string& kind, const PolicyContext& context) {
  check_policy_kind(kind);
  for (const auto& e : kPolicies) {
    if (kind == e.kind) {
      return e.make(context);
    }
  }
  return nullptr;  // not reached: check_policy_kind threw
}

}  // namespace crossplan::sim
