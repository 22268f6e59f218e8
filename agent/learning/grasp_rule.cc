#include "agent/learning/grasp_rule.h"

#include <array>
#include <cstddef>

namespace irl::agent::learning {
namespace {

// The name of each grasp rule, in enum order.
constexpr std::array<const char*, 2> kGraspRuleNames = {"gripper", "thesis_argmax_pca"};
static_assert(kGraspRuleNames.size() == static_cast<std::size_t>(GraspRule::kThesisArgmaxPca) + 1,
              "one name per grasp rule");

}  // namespace

const char* GraspRuleName(GraspRule rule) { return kGraspRuleNames[static_cast<std::size_t>(rule)]; }

std::optional<GraspRule> GraspRuleFromName(const std::string& name) {
  for (std::size_t i = 0; i < kGraspRuleNames.size(); ++i) {
    if (name == kGraspRuleNames[i]) return static_cast<GraspRule>(i);
  }
  return std::nullopt;
}

const std::vector<std::string>& GraspRuleNames() {
  static const std::vector<std::string> names(kGraspRuleNames.begin(), kGraspRuleNames.end());
  return names;
}

}  // namespace irl::agent::learning
