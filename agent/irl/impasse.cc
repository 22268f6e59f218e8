#include "agent/irl/impasse.h"

namespace irl::agent::irl {

const std::vector<std::string>& ImpasseNames() {
  static const std::vector<std::string> names = {
      "unknown_human",          "unknown_goal",       "unknown_object", "unknown_procedure_step",
      "missing_affordance",     "unclear_speech",     "uncertain_prediction"};
  return names;
}

const char* ImpasseName(ImpasseType type) { return ImpasseNames()[static_cast<int>(type)].c_str(); }

std::optional<ImpasseType> ImpasseFromName(const std::string& name) {
  const auto& names = ImpasseNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<ImpasseType>(i);
  }
  return std::nullopt;
}

}  // namespace irl::agent::irl
