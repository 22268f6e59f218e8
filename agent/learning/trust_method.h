// The names of the trust methods of trust_uncertainty.h: one enum and its one name table.
// Readers turn a name into the enum at the file boundary; code switches on the enum; writers
// (result.json, traces, reports) print TrustMethodName.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace irl::agent::learning {

// In report order (the order of AllTrustMethods and TrustMethodNames).
enum class TrustMethod {
  kMapValue,                  // "map_value"
  kTrustNet,                  // "trustnet"
  kTrustNetWeightedEnsemble,  // "trustnet_weighted_ensemble"
  kMcDropout,                 // "mc_dropout"
  kEnsemble,                  // "ensemble"
  kContactCheck,              // "contact_check"
  // "trustnet_practice": the gamma = 1 TrustNet with its logit Platt-scaled to the outcomes of
  // practice grasps the agent executed and sensed (platt_scaling.h); a protocol variant only.
  kTrustNetPractice,
};

const char* TrustMethodName(TrustMethod method);
std::optional<TrustMethod> TrustMethodFromName(const std::string& name);
const std::vector<TrustMethod>& AllTrustMethods();   // in enum order
const std::vector<std::string>& TrustMethodNames();  // their names, in enum order
std::vector<std::string> TrustMethodNames(const std::vector<TrustMethod>& methods);  // in the order given

}  // namespace irl::agent::learning
