// IrlAgent's state and reports: the memories saved to and loaded from the agent-state JSON
// (strictly checked, each error with its key path), what it learned this episode and
// its skills as behaviour-tree JSON.
#include "agent/cognition/irl_agent.h"

#include <set>
#include <stdexcept>

#include "agent/bt/serialization.h"
#include "agent/knowledge/goal.h"
#include "agent/learning/example_codec.h"
#include "agent/learning/trust_net.h"
#include "agent/memory/json_check.h"
#include "sim/io/json_path.h"

namespace irl::agent::cognition {
using nlohmann::json;

json IrlAgent::SaveState() const {
  json parts = json::array();
  for (const auto& [key, word] : part_words_) parts.push_back({{"human", key.first}, {"object", key.second}, {"part", word}});
  json s = {{"format", "irlbench-agent-state"}, {"version", 1}, {"semantic", semantic_.ToJson()},
            {"procedural", procedural_.ToJson()}, {"perceptual", perceptual_.ToJson()}, {"part_words", parts}};
  if (bin_learner_) s["bin_q_network"] = SaveBinState();  // a robot at a bin (bin_skill.cc)
  // Words a person denied saying (speech_repair.cc): never again taken for new words.
  if (!misheard_.empty()) s["misheard_words"] = json(std::vector<std::string>(misheard_.begin(), misheard_.end()));
  return s;
}

void IrlAgent::LoadState(const json& state) {
  namespace jc = memory::json_check;
  jc::Keys(state, {"format", "version", "semantic", "procedural", "perceptual", "part_words", "bin_q_network",
                   "misheard_words"}, "");
  if (jc::String(state, "format", "") != "irlbench-agent-state") jc::Fail("format", "expected \"irlbench-agent-state\"");
  if (jc::Integer(state, "version", "") != 1) jc::Fail("version", "expected 1");
  auto prefixed = [](const std::string& prefix, auto&& f) {
    try {
      return f();
    } catch (const io::JsonInputError& e) {
      throw io::JsonInputError(io::JsonPathJoin(prefix, e.path()), e.message());
    }
  };
  // The members first: a missing one is an error at the root, not inside it.
  const json& sem_json = jc::Member(state, "semantic", "");
  const json& proc_json = jc::Member(state, "procedural", "");
  const json& perc_json = jc::Member(state, "perceptual", "");
  jc::Member(state, "part_words", "");
  memory::SemanticMemory sem = prefixed("semantic", [&] { return memory::SemanticMemory::FromJson(sem_json); });
  memory::ProceduralMemory proc = prefixed("procedural", [&] { return memory::ProceduralMemory::FromJson(proc_json); });
  memory::PerceptualMemory perc = prefixed("perceptual", [&] { return memory::PerceptualMemory::FromJson(perc_json); });
  // The prior skills must be there, and every tree must load.
  for (const char* prior : {"pickup", "putin"}) {
    const memory::SkillRecord* s = proc.Find(prior);
    if (!s || !s->prior) jc::Fail("procedural", std::string("the prior skill \"") + prior + "\" is missing");
  }
  for (const auto& [name, s] : proc.skills()) {
    if (!s.prior) {
      for (std::size_t i = 0; i < s.steps.size(); ++i) {
        if (!proc.Find(s.steps[i].skill) || s.steps[i].skill == name) {
          jc::Fail("procedural", "skill \"" + name + "\" step " + std::to_string(i) + " uses an unknown skill");
        }
      }
      continue;
    }
    try {
      bt::NodeFromJson(BindVariables(s.tree, {{"?obj", "x"}, {"?loc", "hand"}, {"?human", "human_0"}}), *registry_);
    } catch (const std::exception& e) {
      jc::Fail("procedural", "skill \"" + name + "\" tree does not load: " + e.what());
    }
  }
  // Learning a grasp grows pickup's grasp_by_preference fallback (AddHumanBranch): it must be there.
  try {
    json pickup = proc.Find("pickup")->tree;
    AddHumanBranch(&pickup, "human_probe");
  } catch (const std::exception& e) {
    jc::Fail("procedural", std::string("skill \"pickup\" cannot take a person's branch: ") + e.what());
  }
  for (const auto& [key, m] : perc.affordances()) {
    if (m.method != memory::AffordanceMethod::kCnn) continue;
    const std::string pair = "(" + key.first + ", " + key.second + ")";
    try {
      learning::AffordanceModel::Load(m.weights);
    } catch (const std::exception& e) {
      jc::Fail("perceptual.affordances", "the network of " + pair + " does not load: " + e.what());
    }
    try {
      for (const std::string& b : m.examples) learning::DecodeExample(b);
      for (const std::string& b : m.failed_grasps) learning::DecodeExample(b);
      for (const std::string& b : m.held_grasps) learning::DecodeExample(b);
      for (const std::string& b : m.trust_nets) learning::TrustNet::Load(b);
    } catch (const std::exception& e) {
      jc::Fail("perceptual.affordances", "the dataset or trust networks of " + pair + " do not load: " + e.what());
    }
  }
  std::map<std::pair<std::string, std::string>, std::string> parts;
  const json& pw = jc::Array(jc::Member(state, "part_words", ""), "part_words");
  for (std::size_t i = 0; i < pw.size(); ++i) {
    const std::string p = jc::Item("part_words", i);
    jc::Keys(pw[i], {"human", "object", "part"}, p);
    parts[{jc::String(pw[i], "human", p), jc::String(pw[i], "object", p)}] = jc::String(pw[i], "part", p);
  }
  std::set<std::string> misheard;  // optional: states saved before it have none
  if (state.contains("misheard_words")) {
    const json& mw = jc::Array(state["misheard_words"], "misheard_words");
    for (std::size_t i = 0; i < mw.size(); ++i) {
      const std::string p = jc::Item("misheard_words", i);
      if (!mw[i].is_string() || mw[i].get<std::string>().empty()) jc::Fail(p, "expected a non-empty string");
      misheard.insert(mw[i].get<std::string>());
    }
  }
  std::unique_ptr<learning::BinQLearner> bin = LoadBinState(state);
  // Prior people of this scenario's configuration stay known.
  for (const knowledge::Human& h : config_.known_humans) {
    if (!sem.FindHuman(h.tag_id)) sem.UpsertHuman(h, "prior");
  }
  semantic_ = std::move(sem);
  procedural_ = std::move(proc);
  perceptual_ = std::move(perc);
  part_words_ = std::move(parts);
  misheard_ = std::move(misheard);
  if (bin) bin_learner_ = std::move(bin);
  RefreshVocabulary();  // the words people taught are the semantic memory's
  networks_.clear();
  estimators_.clear();
}

json IrlAgent::KnowledgeReport() const {
  json humans = json::array();
  for (const auto& [tag, h] : semantic_.humans()) {
    humans.push_back({{"human", h.Key()}, {"name", h.name}, {"dominant_hand", h.dominant_hand}});
  }
  json objects = json::array();
  for (const auto& [word, a] : perceptual_.appearances()) objects.push_back(word);
  json tasks = json::array();
  for (const auto& [name, s] : procedural_.skills()) {
    if (s.prior) continue;
    json steps = json::array();
    for (const auto& st : s.steps) steps.push_back(knowledge::ToString(st));
    const auto g = semantic_.TaskGoal(name);
    tasks.push_back({{"task", name + "(?obj)"}, {"goal", g ? knowledge::ToString(*g) : ""}, {"steps", steps}});
  }
  json prefs = json::array();
  for (const auto& [key, m] : perceptual_.affordances()) {
    const auto it = part_words_.find(key);
    prefs.push_back({{"human", key.first}, {"object", key.second}, {"method", memory::AffordanceMethodName(m.method)},
                     {"part_word", it == part_words_.end() ? "" : it->second},
                     {"demonstrations", m.demos.size()}});
  }
  for (const auto& [key, owner] : perceptual_.shares()) {  // reused preferences: the owner's model
    const memory::AffordanceModel* m = perceptual_.Affordance(key.first, key.second);
    const auto it = part_words_.find(key);
    prefs.push_back({{"human", key.first}, {"object", key.second}, {"method", memory::AffordanceMethodName(m->method)},
                     {"part_word", it == part_words_.end() ? "" : it->second},
                     {"demonstrations", m->demos.size()}, {"uses", owner}});
  }
  return {{"learned_this_episode", learned_},
          {"known", {{"humans", humans}, {"objects", objects}, {"tasks", tasks}, {"grasp_preferences", prefs}}},
          {"memory_sizes", {{"semantic_concepts", semantic_.concepts().size()},
                            {"working_entities", working_.entities().size()},
                            {"working_predicates", working_.predicates().size()},
                            {"episodic_episodes", episodic_.episodes().size()},
                            {"procedural_skills", procedural_.skills().size()}}}};
}

json IrlAgent::SkillTrees() const {
  json out = json::object();
  for (const auto& [name, s] : procedural_.skills()) {
    std::vector<std::string> args;
    for (const auto& p : s.params) args.push_back(p);
    out[name] = ExpandSkill(name, args, procedural_, semantic_, "?human");
  }
  return out;
}

}  // namespace irl::agent::cognition
