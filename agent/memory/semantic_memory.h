// Semantic memory (thesis 3.2.1): a graph of concepts grounded to words, and the database
// of people. A concept is a task, a skill, an object, a location, a relation or a person;
// words of the domain vocabulary ground to concepts ("wrench" -> object concept #7). A word
// the lexicon knows but no concept grounds is exactly what the IRL process must learn
// (unknown object, unknown task). Relations are labelled edges: goal_of, step_of, is_a,
// prefers. Every concept has a unique integer id.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/knowledge/goal.h"
#include "agent/knowledge/human.h"

namespace irl::agent::memory {

enum class ConceptKind { kTask, kSkill, kObject, kLocation, kRelation, kHuman };
const char* ConceptKindName(ConceptKind kind);
std::optional<ConceptKind> ConceptKindFromName(const std::string& name);

struct Concept {
  int id = -1;
  ConceptKind kind = ConceptKind::kObject;
  std::string label;               // canonical symbol: "screwdriver", "give", "human_1"
  std::vector<std::string> words;  // lemmas that ground to it
  std::string learned_from;        // "prior" or e.g. "human_1 at 12.3 s"
};

struct ConceptEdge {
  int from = -1;
  std::string relation;  // goal_of, step_of, is_a, prefers
  int to = -1;
};

class SemanticMemory {
 public:
  // Adds a concept (or returns the id of the existing one of that kind and label, adding
  // the words it did not have).
  int AddConcept(ConceptKind kind, const std::string& label, const std::vector<std::string>& words,
                 const std::string& learned_from);
  // The concept a word grounds to, of that kind; nullptr if none.
  const Concept* Ground(const std::string& word, ConceptKind kind) const;
  const Concept* Find(ConceptKind kind, const std::string& label) const;
  const Concept* Get(int id) const;
  void Relate(int from, const std::string& relation, int to);
  // Withdraws a concept and its edges (a word taught wrongly); false if there is none.
  bool RemoveConcept(ConceptKind kind, const std::string& label);
  std::vector<int> Related(int from, const std::string& relation) const;

  // Goals of tasks (in variables: give(?obj) -> In(?obj, hand)).
  void SetTaskGoal(const std::string& task, const knowledge::Goal& goal);
  std::optional<knowledge::Goal> TaskGoal(const std::string& task) const;

  // The database of people, by tag id.
  const knowledge::Human* FindHuman(int tag_id) const;
  void UpsertHuman(const knowledge::Human& human, const std::string& learned_from);
  const std::map<int, knowledge::Human>& humans() const { return humans_; }

  const std::vector<Concept>& concepts() const { return concepts_; }
  const std::vector<ConceptEdge>& edges() const { return edges_; }

  nlohmann::json ToJson() const;
  // Throws io::JsonInputError (sim/io/json_path.h: key path, what is wrong) on a malformed document.
  static SemanticMemory FromJson(const nlohmann::json& j);

 private:
  std::vector<Concept> concepts_;
  std::vector<ConceptEdge> edges_;
  std::map<std::string, knowledge::Goal> task_goals_;
  std::map<int, knowledge::Human> humans_;
  int next_id_ = 1;
};

}  // namespace irl::agent::memory
