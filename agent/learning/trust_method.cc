#include "agent/learning/trust_method.h"

#include <array>
#include <cstddef>

namespace irl::agent::learning {
namespace {

// The name of each trust method, in enum order.
constexpr std::array<const char*, 7> kTrustMethodNames = {"map_value",  "trustnet", "trustnet_weighted_ensemble",
                                                          "mc_dropout", "ensemble", "contact_check",
                                                          "trustnet_practice"};
static_assert(kTrustMethodNames.size() == static_cast<std::size_t>(TrustMethod::kTrustNetPractice) + 1,
              "one name per trust method");

}  // namespace

const char* TrustMethodName(TrustMethod method) { return kTrustMethodNames[static_cast<std::size_t>(method)]; }

std::optional<TrustMethod> TrustMethodFromName(const std::string& name) {
  for (std::size_t i = 0; i < kTrustMethodNames.size(); ++i) {
    if (name == kTrustMethodNames[i]) return static_cast<TrustMethod>(i);
  }
  return std::nullopt;
}

const std::vector<TrustMethod>& AllTrustMethods() {
  static const std::vector<TrustMethod> methods = [] {
    std::vector<TrustMethod> m;
    for (std::size_t i = 0; i < kTrustMethodNames.size(); ++i) m.push_back(static_cast<TrustMethod>(i));
    return m;
  }();
  return methods;
}

const std::vector<std::string>& TrustMethodNames() {
  static const std::vector<std::string> names(kTrustMethodNames.begin(), kTrustMethodNames.end());
  return names;
}

std::vector<std::string> TrustMethodNames(const std::vector<TrustMethod>& methods) {
  std::vector<std::string> names;
  for (TrustMethod m : methods) names.push_back(TrustMethodName(m));
  return names;
}

}  // namespace irl::agent::learning
