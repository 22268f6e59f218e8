// The names of the grasp pipeline's rules (grasp_pipeline.h: which grasp is taken from the map
// G on the shape I): one enum and its one name table. Readers turn a name into the enum at the
// file boundary; code switches on the enum; writers print GraspRuleName.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace irl::agent::learning {

enum class GraspRule {
  kGripperAware,     // "gripper": the 2F-85's pads closed on I, scored by G under both pads (gripper_grasp.h)
  kThesisArgmaxPca,  // "thesis_argmax_pca": argmax of G, jaws across the local PCA axis (GraspFromMap)
};

const char* GraspRuleName(GraspRule rule);
std::optional<GraspRule> GraspRuleFromName(const std::string& name);
const std::vector<std::string>& GraspRuleNames();  // in enum order

}  // namespace irl::agent::learning
