#include "agent/cognition/impasse.h"

#include <array>
#include <cstddef>

namespace irl::agent::cognition {

namespace {

// The name of each impasse type, in enum order: what the trees' "impasse" parameters, the
// questions' "question" field and result.json's questions by type say.
constexpr std::array<const char*, 12> kImpasseNames = {
    "unknown_human",      "unknown_goal",   "unknown_object",       "unknown_procedure_step",
    "missing_affordance", "unclear_speech", "uncertain_prediction", "unclear_word",
    "unknown_word",       "synonym",        "contradiction",        "repair"};
static_assert(kImpasseNames.size() == static_cast<std::size_t>(ImpasseType::kRepair) + 1,
              "one name per impasse type");

}  // namespace

const std::vector<std::string>& ImpasseNames() {
  static const std::vector<std::string> names(kImpasseNames.begin(), kImpasseNames.end());
  return names;
}

const char* ImpasseName(ImpasseType type) { return kImpasseNames[static_cast<std::size_t>(type)]; }

std::optional<ImpasseType> ImpasseFromName(const std::string& name) {
  for (std::size_t i = 0; i < kImpasseNames.size(); ++i) {
    if (name == kImpasseNames[i]) return static_cast<ImpasseType>(i);
  }
  return std::nullopt;
}

}  // namespace irl::agent::cognition
