// IrlAgent's preference reuse (thesis 7.3.4): after a new person's grasp demonstration, the
// networks other people taught for the object are compared with it (agent/learning/
// preference_agreement.h); an agreeing one is reused for the person instead of training a new
// network (docs/dialogue.md, "Preference reuse").
#include "agent/cognition/irl_agent.h"

#include <cstdlib>

#include "agent/learning/preference_agreement.h"

namespace irl::agent::cognition {
using nlohmann::json;

std::optional<std::string> IrlAgent::MatchingPreference(const std::string& human_key, const std::string& object,
                                                        const std::vector<memory::AffordanceDemo>& demos,
                                                        const SceneObject& o, json* report) const {
  *report = json::array();
  if (config_.affordance_method != memory::AffordanceMethod::kCnn) return std::nullopt;
  std::optional<learning::TrainingExample> ex;
  std::optional<std::string> best;
  double best_score = 0.0;
  // Own models only: each trained network once, in (person, object) order.
  for (const auto& [key, m] : perceptual_.affordances()) {
    if (key.second != object || key.first == human_key || m.method != memory::AffordanceMethod::kCnn) continue;
    if (!ex) ex = DemonstrationExample(demos, o);
    const learning::PreferenceAgreement a = learning::ComparePreference(Network(key.first, object).Predict(ex->shape),
                                                                        ex->shape, ex->labels);
    report->push_back({{"human", key.first}, {"score", a.score}, {"authorised_mean", a.authorised_mean},
                       {"prohibited_mean", a.prohibited_mean}, {"argmax_authorised", a.argmax_authorised},
                       {"agrees", a.agrees}});
    if (a.agrees && (!best || a.score > best_score)) {
      best = key.first;
      best_score = a.score;
    }
  }
  return best;
}

void IrlAgent::ReusePreference(const std::string& human_key, const std::string& owner_key, const Pending& p,
                               const json& comparison, double now, io::AgentOutput& out) {
  const std::string& object = p.about;
  perceptual_.ShareAffordance(human_key, object, owner_key);
  networks_.erase({human_key, object});
  estimators_.erase({human_key, object});
  shown_this_request_.insert(object);  // the next grasp of it in this request follows the lesson
  // The part word: the person's own ("by the handle"), else the one the owner taught with.
  std::string part = p.part_word;
  if (part.empty()) {
    const auto it = part_words_.find({owner_key, object});
    if (it != part_words_.end()) part = it->second;
  }
  if (!part.empty()) part_words_[{human_key, object}] = part;
  memory::SkillRecord* pickup = procedural_.FindMutable("pickup");
  const bool added = AddHumanBranch(&pickup->tree, human_key);
  const memory::AffordanceModel* m = perceptual_.Affordance(human_key, object);
  learned_.push_back({{"kind", "affordance"}, {"human", human_key}, {"object", object},
                      {"method", memory::AffordanceMethodName(m->method)}, {"part_word", part},
                      {"asked", ImpasseName(p.type)}, {"demonstrations", p.demos.size()}, {"training", nullptr},
                      {"reused_from", owner_key}, {"compared", comparison}, {"time_s", now}});
  Trace({{"learning", "affordance network, reused"}, {"human", human_key}, {"object", object},
         {"reused_from", owner_key}, {"compared", comparison}});
  Trace({{"memory", "perceptual"}, {"write", "affordance (" + human_key + ", " + object + ") uses (" + owner_key + ", " + object + ")"}});
  if (added) Trace({{"memory", "procedural"}, {"write", "pickup: branch " + human_key}});
  io::LessonReport lesson;
  lesson.human = human_key;
  lesson.object = object;
  lesson.reused_from = owner_key;
  lesson.time_s = now;
  out.lessons.push_back(lesson);
  std::string owner_name = owner_key;
  if (owner_key.rfind("human_", 0) == 0) {
    if (const knowledge::Human* h = semantic_.FindHuman(std::atoi(owner_key.substr(6).c_str()))) owner_name = h->name;
  }
  Say("Thank you. You take the " + object + " like " + owner_name + (part.empty() ? "" : ", by the " + part) +
          ": I will take it like this.",
      "say", now, out);
}

}  // namespace irl::agent::cognition
