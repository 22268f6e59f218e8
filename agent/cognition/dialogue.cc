// IrlAgent's dialogue (thesis 3.3, 6.2.1): the question text of each impasse, identifying
// the person by their tag, listening (keyboard entries, speech), the answers that teach it
// (goal, procedure step, object by pointing, grasp demonstrations) and the explanations.
#include "agent/cognition/irl_agent.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>

#include "agent/cognition/explainer.h"
#include "agent/cognition/object_frame.h"
#include "agent/knowledge/goal.h"

namespace irl::agent::cognition {
using nlohmann::json;

void IrlAgent::Ask(ImpasseType type, const std::string& about, double now, io::AgentOutput& out) {
  std::string text;
  const std::string task_obj =
      request_ && !request_->args.empty() ? request_->task + " the " + request_->args[0] : about;
  switch (type) {
    case ImpasseType::kUnknownHuman:
      text = current_tag_ < 0 ? "Hello! Please show me your tag."
                              : "Hello! I do not know you yet. Please type your name and your dominant hand.";
      break;
    case ImpasseType::kUnknownGoal:
      text = "I do not know how to " + about + ". What is the goal of " + about + "?";
      break;
    case ImpasseType::kUnknownObject:
      text = "I do not know what a " + about + " is. Please point at the " + about + ".";
      break;
    case ImpasseType::kUnknownProcedureStep: {
      const memory::SkillRecord* s = procedural_.Find(about);
      text = s && !s->steps.empty() ? "What should I do next to " + task_obj + "?"
                                    : "What is the first step to " + task_obj + "?";
      break;
    }
    case ImpasseType::kMissingAffordance:
      text = "Please show me where to take the " + about + ", and where not to.";
      break;
    case ImpasseType::kUnclearSpeech:
      text = "Sorry, I did not understand. Can you repeat?";
      break;
    case ImpasseType::kUnknownWord:
      text = "I do not know '" + about + "'. Is it a task or an object?";
      break;
    case ImpasseType::kSynonym: {
      const std::size_t eq = about.find('=');
      text = "Is " + about.substr(0, eq) + " the same as " + about.substr(eq + 1) + "?";
      break;
    }
    case ImpasseType::kContradiction: {
      const std::size_t eq = about.find('=');
      text = "You said the " + about.substr(0, eq) + ", but you point at the " + about.substr(eq + 1) +
             ". Which one do you mean?";
      break;
    }
    case ImpasseType::kUnclearWord:
      if (about.rfind("confirm:", 0) == 0) text = "Did you say '" + about.substr(8) + "'?";
      else if (about == "after:") text = "I did not get your first word. Can you say just that word?";
      else text = "I did not get the word after '" + about.substr(6) + "'. Can you say just that word?";
      break;

    case ImpasseType::kUncertainPrediction:
      text = "I am not sure where to take the " + about + ". Please show me.";
      break;
    case ImpasseType::kRepair:
      if (about == "stop") {
        text = "I stopped. Shall I continue?";
      } else {  // "missing_affordance:<object>": a demonstration taken back
        const std::string object = about.substr(about.find(':') + 1);
        text = "Sorry, I forget that. Please show me again where to take the " + object + ", and where not to.";
      }
      break;
  }
  io::Speech s;
  s.speaker = "robot";
  s.text = text;
  s.time_s = now;
  s.act = "ask";
  s.question = ImpasseName(type);
  s.about = about;
  out.speech.push_back(s);
  if (type != ImpasseType::kUnclearSpeech && type != ImpasseType::kUnclearWord) {
    Pending p;
    p.type = type;
    p.about = about;
    p.asked_s = now;
    if (pending_ && pending_->type == type && pending_->about == about) p.asked = pending_->asked + 1;
    pending_ = p;
  }
  Trace({{"question", ImpasseName(type)}, {"about", about}});
}

void IrlAgent::Identify(const io::Observation& obs, io::AgentOutput& out) {
  for (int id : percepts_.tag_ids) {
    if (id == current_tag_) continue;
    current_tag_ = id;
    Trace({{"identified", "human_" + std::to_string(id)}});
    const knowledge::Human* h = semantic_.FindHuman(id);
    if (h && h->Characterised()) {
      Say("Hello " + h->name + ".", "greet", obs.time_s, out, h->Key());
    } else if (!pending_ || pending_->type != ImpasseType::kUnknownHuman) {
      Ask(ImpasseType::kUnknownHuman, "human_" + std::to_string(id), obs.time_s, out);
    }
    break;
  }
}

void IrlAgent::Listen(const io::Heard& heard, double now, io::AgentOutput& out) {
  for (const io::KeyboardEntry& k : heard.keyboard) {
    if (!pending_ || pending_->type != ImpasseType::kUnknownHuman || current_tag_ < 0) continue;
    if (k.field == "name") pending_->name = k.value;
    if (k.field == "dominant_hand" && (k.value == "left" || k.value == "right")) pending_->dominant_hand = k.value;
    if (!pending_->name.empty() && !pending_->dominant_hand.empty()) {
      knowledge::Human h;
      h.tag_id = current_tag_;
      h.name = pending_->name;
      h.dominant_hand = pending_->dominant_hand;
      semantic_.UpsertHuman(h, Learned(now));
      learned_.push_back({{"kind", "human"}, {"human", h.Key()}, {"name", h.name},
                          {"dominant_hand", h.dominant_hand}, {"time_s", now}});
      Trace({{"memory", "semantic"}, {"write", "human " + h.Key() + " = " + h.name + ", " + h.dominant_hand + "-handed"}});
      pending_.reset();
      Say("Nice to meet you, " + h.name + ".", "greet", now, out, h.Key());
    }
  }
  for (const io::Speech& s : heard.speech) {
    if (HearRepair(s, now, out)) continue;
    const std::optional<language::ParsedUtterance> understood = Understand(s, now, out);
    if (!understood) continue;
    const language::ParsedUtterance& u = *understood;
    if (u.intent == language::Intent::kWhy || u.intent == language::Intent::kWhat ||
        u.intent == language::Intent::kHow) {
      Say(Explain(u.intent), "explain", now, out, language::IntentName(u.intent));
      continue;
    }
    if (pending_) {
      HandleAnswer(u, now, out);
      continue;
    }
    HearRequest(u, now, out);
  }
}

void IrlAgent::HandleAnswer(const language::ParsedUtterance& u, double now, io::AgentOutput& out) {
  Pending& p = *pending_;
  const auto reask = [&]() {
    const ImpasseType t = p.type;
    const std::string about = p.about;
    Ask(t, about, now, out);
  };
  switch (p.type) {
    case ImpasseType::kUnknownHuman:
      reask();  // answered at the keyboard, not by speech
      return;
    case ImpasseType::kUnknownGoal: {
      if (u.intent != language::Intent::kGoalStatement || u.goal_object.empty() || u.location.empty()) return reask();
      const std::string rel = u.relation == "on" ? "On" : "In";
      knowledge::Goal g{{{rel, {u.goal_object, u.location}}}};
      std::map<std::string, std::string> bind;
      if (request_ && !request_->args.empty()) bind["?obj"] = request_->args[0];
      const knowledge::Goal general = knowledge::Generalise(g, bind);
      semantic_.SetTaskGoal(p.about, general);
      const int task = semantic_.AddConcept(memory::ConceptKind::kTask, p.about, {p.about}, Learned(now));
      const int loc = semantic_.AddConcept(memory::ConceptKind::kLocation, u.location, {u.location}, "prior");
      semantic_.Relate(task, "goal_of", loc);
      if (!procedural_.Find(p.about)) procedural_.Add({p.about, {"?obj"}, false, {}, nullptr, Learned(now)});
      RefreshVocabulary();
      learned_.push_back({{"kind", "goal"}, {"task", p.about}, {"goal", knowledge::ToString(general)}, {"time_s", now}});
      Trace({{"memory", "semantic"}, {"write", "goal of " + p.about + " = " + knowledge::ToString(general)}});
      Say("I see: the goal of " + p.about + " is " + knowledge::ToString(knowledge::Bind(general, bind)) + ".",
          "say", now, out);
      pending_.reset();
      RebuildTree();
      return;
    }
    case ImpasseType::kUnknownProcedureStep: {
      // A known skill with all its arguments ("putin" with its location lost is no step).
      if (u.intent != language::Intent::kCommand || u.verb.empty() || !procedural_.Find(u.verb) || u.verb == p.about ||
          !CompleteRequest(u)) {
        return reask();
      }
      knowledge::SkillStep step{u.verb, u.objects};
      if (step.args.empty() && !u.location.empty()) step.args.push_back(u.location);
      if (request_) {
        for (auto& a : step.args) {
          if (!request_->args.empty() && a == request_->args[0]) a = "?obj";
        }
      }
      memory::SkillRecord* task = procedural_.FindMutable(p.about);
      if (!task) return reask();
      task->steps.push_back(step);
      learned_.push_back({{"kind", "procedure_step"}, {"task", p.about}, {"step", knowledge::ToString(step)},
                          {"index", task->steps.size() - 1}, {"time_s", now}});
      Trace({{"memory", "procedural"}, {"write", p.about + " += " + knowledge::ToString(step)}});
      Say("OK, " + u.text + ".", "say", now, out);
      pending_.reset();
      RebuildTree();
      return;
    }
    case ImpasseType::kUnknownObject: {
      const bool names_it = std::find(u.objects.begin(), u.objects.end(), p.about) != u.objects.end();
      if (!names_it) return reask();
      const SceneObject* best = PointedObject();
      if (!best) {
        Say("I cannot see where you are pointing.", "say", now, out);
        return reask();
      }
      const std::string word = p.about;
      if (AskIfContradicted(word, *best, ImpasseType::kUnknownObject, now, out)) return;
      LearnObject(word, *best, now, out);
      pending_.reset();
      RebuildTree();
      return;
    }
    case ImpasseType::kMissingAffordance:
    case ImpasseType::kUncertainPrediction: {
      const SceneObject* o = FindInScene(p.about);
      if (u.intent == language::Intent::kYes) {
        bool any = false;
        for (const auto& d : p.demos) any = any || d.authorised;
        if (!any || !o) return reask();
        const std::string human = CurrentHumanKey();
        json train_report = nullptr;
        const bool refine = p.type == ImpasseType::kUncertainPrediction;
        // A first lesson: another person's network that agrees with it is reused (no training).
        json compared = json::array();
        if (!refine) {
          if (const auto owner = MatchingPreference(human, p.about, p.demos, *o, &compared)) {
            ReusePreference(human, *owner, p, compared, now, out);
            pending_.reset();
            RebuildTree();
            return;
          }
        }
        const memory::AffordanceModel m = LearnGrasp(human, p.about, p.demos, *o, refine, now, &train_report);
        // The cached networks of everyone using this model: the person, and who shares it.
        networks_.erase({human, p.about});
        estimators_.erase({human, p.about});
        for (const auto& [key, owner] : perceptual_.shares()) {
          if (key.second != p.about || owner != human) continue;
          networks_.erase(key);
          estimators_.erase(key);
        }
        if (m.method == memory::AffordanceMethod::kCnn) {
          json trace = {{"learning", refine ? "affordance network, refined" : "affordance network"}, {"human", human},
                        {"object", p.about}, {"report", train_report}};
          if (!compared.empty()) trace["compared"] = compared;
          Trace(trace);
        }
        io::LessonReport lesson;
        lesson.human = human;
        lesson.object = p.about;
        lesson.trained = m.method == memory::AffordanceMethod::kCnn;
        lesson.time_s = now;
        out.lessons.push_back(lesson);
        perceptual_.SetAffordance(human, p.about, m);
        last_lesson_ = Lesson{human, p.about};
        shown_this_request_.insert(p.about);  // the next grasp of it in this request follows the lesson
        if (!p.part_word.empty()) part_words_[{human, p.about}] = p.part_word;
        memory::SkillRecord* pickup = procedural_.FindMutable("pickup");
        const bool added = AddHumanBranch(&pickup->tree, human);
        learned_.push_back({{"kind", "affordance"}, {"human", human}, {"object", p.about},
                            {"method", memory::AffordanceMethodName(m.method)}, {"part_word", p.part_word}, {"asked", ImpasseName(p.type)},
                            {"demonstrations", p.demos.size()}, {"training", train_report}, {"time_s", now}});
        if (!compared.empty()) learned_.back()["compared"] = compared;
        Trace({{"memory", "perceptual"}, {"write", "affordance (" + human + ", " + p.about + ")"}});
        if (added) Trace({{"memory", "procedural"}, {"write", "pickup: branch " + human}});
        Say("Thank you, I will take the " + p.about + " like this.", "say", now, out);
        pending_.reset();
        RebuildTree();
        return;
      }
      const bool authorised = u.intent == language::Intent::kCommand || NamesAuthorisedPart(u);
      const bool prohibited = u.intent == language::Intent::kNo;
      if (!authorised && !prohibited) return reask();
      if (!o || !percepts_.thumb_B || !percepts_.index_B) {
        // A demonstration the agent cannot see is an answer it cannot use: it counts as one more
        // ask of the question (Pending::asked), so the request is given up once the asks and such
        // answers exceed the agent's limit (kMaxAsksPerItem, irl_agent.cc) instead of forever.
        ++p.asked;
        Say("I cannot see your fingers on the " + p.about + ". Please show me again.", "say", now, out, "retry");
        return;
      }
      memory::AffordanceDemo d;
      d.authorised = authorised;
      d.thumb_B = *percepts_.thumb_B;
      d.index_B = *percepts_.index_B;
      d.midpoint_O = ToObjectFrame(o->proto, 0.5 * (d.thumb_B + d.index_B));
      d.height_m = 0.5 * (d.thumb_B.z() + d.index_B.z()) - config_.body.table_z_B;
      const Eigen::Vector3d dir = d.index_B - d.thumb_B;
      d.closing_O = std::atan2(dir.y(), dir.x()) - o->proto.heading_rad;
      d.time_s = now;
      p.demos.push_back(d);
      if (authorised && !u.part.empty()) p.part_word = u.part;
      Trace({{"demonstration", authorised ? "authorised" : "prohibited"}, {"object", p.about},
             {"midpoint_O", {d.midpoint_O.x(), d.midpoint_O.y()}}});
      Say(authorised ? "I see, here." : "I see, not there.", "say", now, out);
      return;
    }
    case ImpasseType::kUnknownWord:
    case ImpasseType::kSynonym:
      return HandleWordAnswer(u, now, out);
    case ImpasseType::kContradiction:
      return HandleContradiction(u, now, out);
    case ImpasseType::kRepair:
      return HandleRepairAnswer(u, now, out);
    case ImpasseType::kUnclearSpeech:
    case ImpasseType::kUnclearWord:
      return;
  }
}

std::string IrlAgent::Explain(language::Intent intent) const {
  ExplanationInput in;
  if (request_) {
    in.request_text = last_request_text_;
    in.task = request_->task;
    in.object = request_->args.empty() ? "" : request_->args[0];
    if (const memory::SkillRecord* s = procedural_.Find(request_->task)) {
      for (const auto& st : s->steps) {
        std::vector<std::string> args = st.args;
        for (auto& a : args) {
          if (a == "?obj") a = in.object;
        }
        in.procedure.push_back(knowledge::ToString(knowledge::SkillStep{st.skill, args}));
      }
    }
    if (const auto g = semantic_.TaskGoal(request_->task)) {
      in.goal = knowledge::ToString(knowledge::Bind(*g, {{"?obj", in.object}}));
    }
    if (request_->task == "binpick") {  // the prior bin skill: one step, its goal an empty bin
      in.procedure = {ToString(*request_)};
      in.goal = "Empty(" + in.object + ")";
    }
  }
  if (tree_) {
    // The deepest running node, and its ancestors.
    const bt::Node* deepest = nullptr;
    int depth = -1;
    bt::ForEachNode(tree_->root(), [&](const bt::Node& n, int d) {
      if (n.IsRunning() && d > depth) {
        deepest = &n;
        depth = d;
      }
    });
    for (const bt::Node* n = deepest; n; n = n->parent()) in.running_path.insert(in.running_path.begin(), n->name());
  }
  if (const knowledge::Human* h = CurrentHuman()) {
    in.person_name = h->name;
    in.dominant_hand = h->dominant_hand;
  }
  if (!last_grasp_human_.empty()) {
    const int tag = std::atoi(last_grasp_human_.substr(6).c_str());
    if (const knowledge::Human* h = semantic_.FindHuman(tag)) in.preference_owner = h->name;
    in.preference_part = last_grasp_part_;
  }
  if (pending_) {
    in.pending_question = pending_->type;
    in.pending_about = pending_->about;
  }
  switch (intent) {
    case language::Intent::kWhy: return ExplainWhy(in);
    case language::Intent::kHow: return ExplainHow(in);
    default: return ExplainWhat(in);
  }
}

}  // namespace irl::agent::cognition
