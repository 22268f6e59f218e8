// Ontology (thesis 3.1): a person the robot works with. Identified by the ArUco tag they
// show (thesis 6.2.3); their characteristics are entered once (keyboard) and kept in the
// semantic memory's database of people.
#pragma once

#include <string>

namespace irl::agent::knowledge {

struct Human {
  int tag_id = -1;             // ArUco DICT_4X4_50 id: the person's unique identifier
  std::string name;            // empty until told
  std::string dominant_hand;   // "left" | "right"; empty until told
  bool Characterised() const { return !name.empty() && !dominant_hand.empty(); }
  // Key used for per-person knowledge (affordance models, tree branches): "human_<tag>".
  std::string Key() const { return "human_" + std::to_string(tag_id); }
};

}  // namespace irl::agent::knowledge
