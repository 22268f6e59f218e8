#include "agent/memory/semantic_memory.h"

#include <algorithm>

#include "agent/memory/json_check.h"

namespace irl::agent::memory {
namespace jc = json_check;
using nlohmann::json;

namespace {
constexpr std::pair<ConceptKind, const char*> kKindNames[] = {
    {ConceptKind::kTask, "task"},         {ConceptKind::kSkill, "skill"},
    {ConceptKind::kObject, "object"},     {ConceptKind::kLocation, "location"},
    {ConceptKind::kRelation, "relation"}, {ConceptKind::kHuman, "human"}};
}  // namespace

const char* ConceptKindName(ConceptKind kind) {
  for (const auto& [k, n] : kKindNames) {
    if (k == kind) return n;
  }
  return "?";
}

std::optional<ConceptKind> ConceptKindFromName(const std::string& name) {
  for (const auto& [k, n] : kKindNames) {
    if (name == n) return k;
  }
  return std::nullopt;
}

int SemanticMemory::AddConcept(ConceptKind kind, const std::string& label,
                               const std::vector<std::string>& words, const std::string& learned_from) {
  for (Concept& c : concepts_) {
    if (c.kind == kind && c.label == label) {
      for (const auto& w : words) {
        if (std::find(c.words.begin(), c.words.end(), w) == c.words.end()) c.words.push_back(w);
      }
      return c.id;
    }
  }
  Concept c;
  c.id = next_id_++;
  c.kind = kind;
  c.label = label;
  c.words = words;
  c.learned_from = learned_from;
  concepts_.push_back(c);
  return c.id;
}

bool SemanticMemory::RemoveConcept(ConceptKind kind, const std::string& label) {
  const auto it = std::find_if(concepts_.begin(), concepts_.end(),
                               [&](const Concept& c) { return c.kind == kind && c.label == label; });
  if (it == concepts_.end()) return false;
  const int id = it->id;
  concepts_.erase(it);
  edges_.erase(std::remove_if(edges_.begin(), edges_.end(),
                              [id](const ConceptEdge& e) { return e.from == id || e.to == id; }),
               edges_.end());
  return true;
}

const Concept* SemanticMemory::Ground(const std::string& word, ConceptKind kind) const {
  for (const Concept& c : concepts_) {
    if (c.kind == kind && std::find(c.words.begin(), c.words.end(), word) != c.words.end()) return &c;
  }
  return nullptr;
}

const Concept* SemanticMemory::Find(ConceptKind kind, const std::string& label) const {
  for (const Concept& c : concepts_) {
    if (c.kind == kind && c.label == label) return &c;
  }
  return nullptr;
}

const Concept* SemanticMemory::Get(int id) const {
  for (const Concept& c : concepts_) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

void SemanticMemory::Relate(int from, const std::string& relation, int to) {
  for (const ConceptEdge& e : edges_) {
    if (e.from == from && e.relation == relation && e.to == to) return;
  }
  edges_.push_back({from, relation, to});
}

std::vector<int> SemanticMemory::Related(int from, const std::string& relation) const {
  std::vector<int> out;
  for (const ConceptEdge& e : edges_) {
    if (e.from == from && e.relation == relation) out.push_back(e.to);
  }
  return out;
}

void SemanticMemory::SetTaskGoal(const std::string& task, const knowledge::Goal& goal) {
  task_goals_[task] = goal;
}

std::optional<knowledge::Goal> SemanticMemory::TaskGoal(const std::string& task) const {
  const auto it = task_goals_.find(task);
  if (it == task_goals_.end()) return std::nullopt;
  return it->second;
}

const knowledge::Human* SemanticMemory::FindHuman(int tag_id) const {
  const auto it = humans_.find(tag_id);
  return it == humans_.end() ? nullptr : &it->second;
}

void SemanticMemory::UpsertHuman(const knowledge::Human& human, const std::string& learned_from) {
  humans_[human.tag_id] = human;
  AddConcept(ConceptKind::kHuman, human.Key(), human.name.empty() ? std::vector<std::string>{}
                                                                  : std::vector<std::string>{human.name},
             learned_from);
}

json SemanticMemory::ToJson() const {
  json concepts = json::array();
  for (const Concept& c : concepts_) {
    concepts.push_back({{"id", c.id}, {"kind", ConceptKindName(c.kind)}, {"label", c.label},
                        {"words", c.words}, {"learned_from", c.learned_from}});
  }
  json edges = json::array();
  for (const ConceptEdge& e : edges_) edges.push_back({{"from", e.from}, {"relation", e.relation}, {"to", e.to}});
  json goals = json::object();
  for (const auto& [task, g] : task_goals_) goals[task] = knowledge::ToString(g);
  json humans = json::array();
  for (const auto& [tag, h] : humans_) {
    humans.push_back({{"tag_id", h.tag_id}, {"name", h.name}, {"dominant_hand", h.dominant_hand}});
  }
  return {{"concepts", concepts}, {"edges", edges}, {"task_goals", goals}, {"humans", humans}};
}

SemanticMemory SemanticMemory::FromJson(const json& j) {
  jc::Keys(j, {"concepts", "edges", "task_goals", "humans"}, "");
  SemanticMemory m;
  const json& concepts = jc::Array(jc::Member(j, "concepts", ""), "concepts");
  for (std::size_t i = 0; i < concepts.size(); ++i) {
    const std::string p = jc::Item("concepts", i);
    const json& c = concepts[i];
    jc::Keys(c, {"id", "kind", "label", "words", "learned_from"}, p);
    Concept out;
    const long long id = jc::Integer(c, "id", p);  // range-checked before the conversion to int
    if (id < 1 || id > 1000000) jc::Fail(jc::Child(p, "id"), "expected an id in 1..1000000");
    out.id = static_cast<int>(id);
    for (const Concept& prev : m.concepts_) {
      if (prev.id == out.id) jc::Fail(jc::Child(p, "id"), "duplicate id " + std::to_string(out.id));
    }
    const auto kind = ConceptKindFromName(jc::String(c, "kind", p));
    if (!kind) jc::Fail(jc::Child(p, "kind"), "expected task, skill, object, location, relation or human");
    out.kind = *kind;
    out.label = jc::String(c, "label", p);
    const json& words = jc::Array(jc::Member(c, "words", p), jc::Child(p, "words"));
    for (std::size_t k = 0; k < words.size(); ++k) {
      if (!words[k].is_string()) jc::Fail(jc::Item(jc::Child(p, "words"), k), "expected a string");
      out.words.push_back(words[k].get<std::string>());
    }
    out.learned_from = jc::String(c, "learned_from", p);
    m.next_id_ = std::max(m.next_id_, out.id + 1);
    m.concepts_.push_back(out);
  }
  const json& edges = jc::Array(jc::Member(j, "edges", ""), "edges");
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const std::string p = jc::Item("edges", i);
    jc::Keys(edges[i], {"from", "relation", "to"}, p);
    // Ids are in 1..1000000: anything else names no concept (and must not wrap into one as an int).
    const auto endpoint = [&](const char* key) {
      const long long id = jc::Integer(edges[i], key, p);
      if (id < 1 || id > 1000000 || !m.Get(static_cast<int>(id))) jc::Fail(jc::Child(p, key), "no concept has this id");
      return static_cast<int>(id);
    };
    const int from = endpoint("from");
    const std::string relation = jc::String(edges[i], "relation", p);
    const ConceptEdge e{from, relation, endpoint("to")};
    m.edges_.push_back(e);
  }
  const json& goals = jc::Object(jc::Member(j, "task_goals", ""), "task_goals");
  for (auto it = goals.begin(); it != goals.end(); ++it) {
    const std::string p = jc::Child("task_goals", it.key());
    if (!it->is_string()) jc::Fail(p, "expected a goal such as \"In(?obj, hand)\"");
    const auto g = knowledge::ParseGoal(it->get<std::string>());
    if (!g) jc::Fail(p, "expected a goal such as \"In(?obj, hand)\"");
    m.task_goals_[it.key()] = *g;
  }
  const json& humans = jc::Array(jc::Member(j, "humans", ""), "humans");
  for (std::size_t i = 0; i < humans.size(); ++i) {
    const std::string p = jc::Item("humans", i);
    jc::Keys(humans[i], {"tag_id", "name", "dominant_hand"}, p);
    knowledge::Human h;
    const long long tag = jc::Integer(humans[i], "tag_id", p);
    if (tag < 0 || tag > 49) jc::Fail(jc::Child(p, "tag_id"), "expected an ArUco 4x4_50 id in 0..49");
    h.tag_id = static_cast<int>(tag);
    h.name = jc::String(humans[i], "name", p);
    h.dominant_hand = jc::String(humans[i], "dominant_hand", p);
    if (h.dominant_hand != "left" && h.dominant_hand != "right" && !h.dominant_hand.empty()) {
      jc::Fail(jc::Child(p, "dominant_hand"), "expected \"left\", \"right\" or \"\"");
    }
    if (m.humans_.count(h.tag_id)) jc::Fail(jc::Child(p, "tag_id"), "duplicate tag id");
    m.humans_[h.tag_id] = h;
  }
  return m;
}

}  // namespace irl::agent::memory
