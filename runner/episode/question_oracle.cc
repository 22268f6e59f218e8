#include "runner/episode/question_oracle.h"

namespace irl::runner {

OracleCount OracleMinimumQuestions(const operators::InteractionSpec& spec, const ScriptKnowledge& initial) {
  OracleCount c;
  ScriptKnowledge& k = c.taught;
  k = initial;
  const auto add = [&](const char* type, int n = 1) {
    c.total += n;
    c.by_type[type] += n;
  };
  std::map<std::string, const operators::OperatorSpec*> ops;
  for (const auto& o : spec.operators) ops[o.id] = &o;
  std::pair<std::string, std::string> last_lesson;  // ("grasp" | "object", object word)
  std::pair<int, std::string> last_grasp;
  for (const operators::ScriptStep& s : spec.script) {
    const operators::OperatorSpec& op = *ops.at(s.operator_id);
    if (s.kind == operators::ScriptStep::Kind::kArrive) {
      if (!k.humans.count(op.tag_id)) {
        add("unknown_human");
        k.humans.insert(op.tag_id);
      }
      continue;
    }
    if (s.kind == operators::ScriptStep::Kind::kStop) {
      add("repair");  // "Shall I continue?"
      continue;
    }
    if (s.kind == operators::ScriptStep::Kind::kSay && s.you_are_wrong && s.concurrent) {
      add("repair");  // said during the grasp: the grasp is asked again at once, and shown again
      continue;
    }
    if (s.kind == operators::ScriptStep::Kind::kSay && s.you_are_wrong) {
      // The robot withdraws its last lesson: taught again when next needed.
      if (last_lesson.first == "grasp") k.grasps.erase(last_grasp);
      if (last_lesson.first == "object") k.objects.erase(last_lesson.second);
      last_lesson = {};
      continue;
    }
    if (s.kind == operators::ScriptStep::Kind::kSay && !s.corrects.empty()) {
      // The word taught wrongly is withdrawn; what was learned under it is the meant object's.
      k.objects.erase(s.corrects);
      k.objects.insert(s.corrected_to);
      std::set<std::pair<int, std::string>> grasps;
      for (const auto& [tag, obj] : k.grasps) grasps.insert({tag, obj == s.corrects ? s.corrected_to : obj});
      k.grasps = grasps;
      continue;
    }
    if (s.kind != operators::ScriptStep::Kind::kSay || s.asks_explanation || s.task.empty()) continue;
    if (!k.task_steps.count(s.task)) {
      // A task word outside the vocabulary: asked what it is, taught with its goal.
      add("unknown_word");
      const operators::TaskTeaching* t = operators::ResolvedTeaching(op, s.task);
      const auto own = op.teaching.find(s.task);
      const std::string same_as = own == op.teaching.end() ? "" : own->second.same_as;
      std::string known_with_goal;  // a known task taught with the same goal phrase
      if (t) {
        for (const auto& [task, goal] : k.task_goals) {
          if (goal == t->goal && known_with_goal.empty()) known_with_goal = task;
        }
      }
      if (!known_with_goal.empty()) add("synonym");
      if (!known_with_goal.empty() && same_as == known_with_goal) {
        k.task_steps[s.task] = k.task_steps[known_with_goal];
        if (k.tasks_with_pickup.count(known_with_goal)) k.tasks_with_pickup.insert(s.task);
      } else {
        const std::size_t steps = t ? t->steps.size() : 0;
        add("unknown_procedure_step", static_cast<int>(steps));
        k.task_steps[s.task] = steps;
        if (t) {
          for (const std::string& st : t->steps) {
            if (operators::StepTask(st) == "pickup") k.tasks_with_pickup.insert(s.task);
          }
        }
      }
      if (t) k.task_goals[s.task] = t->goal;
      else add("unknown_goal");  // "a task" alone: its goal is asked next
    }
    bool mistake_due = !s.points_at.empty();
    for (const std::string& meant : s.objects) {
      // A wrong_word mistake: the robot is taught the word they use for it.
      const std::string& obj = meant == s.objects[0] && !s.wrong_word.empty() ? s.wrong_word : meant;
      if (!k.objects.count(obj)) {
        add("unknown_object");
        // Pointed at an object the robot already knows under another word: it asks which.
        if (mistake_due && k.objects.count(s.points_at)) add("contradiction");
        mistake_due = false;
        k.objects.insert(obj);
        last_lesson = {"object", obj};
      }
      if (k.tasks_with_pickup.count(s.task) && !k.grasps.count({op.tag_id, obj})) {
        add("missing_affordance");
        if (!s.wrong_part.empty() && meant == s.objects[0]) add("repair");  // "no, not there": shown again
        k.grasps.insert({op.tag_id, obj});
        last_lesson = {"grasp", obj};
        last_grasp = {op.tag_id, obj};
      }
    }
  }
  return c;
}

}  // namespace irl::runner
