#include "runner/episode/repair_grading.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "runner/episode/episode_support.h"

namespace irl::runner {
using nlohmann::json;

void RepairGrader::Observe(double now_s, const io::JointVector& velocity,
                           const std::vector<operators::MistakeRecord>& mistakes) {
  double fastest = 0.0;
  for (double v : velocity) fastest = std::max(fastest, std::abs(v));
  for (std::size_t i = 0; i < mistakes.size(); ++i) {
    const operators::MistakeRecord& m = mistakes[i];
    if ((m.kind != "stop" && !m.during_grasp) || m.made_s < 0 || now_s <= m.made_s || halt_s_.count(i)) continue;
    if (fastest < kHaltedRadS) halt_s_[i] = now_s - m.made_s;
  }
}

RepairGrades RepairGrader::Grade(const operators::InteractionSpec& spec, const operators::OperatorCrew& crew,
                                 const json& grasps, const json& requests, double end_s) const {
  RepairGrades g;
  for (const operators::ScriptStep& s : spec.script) {
    g.injected += !s.wrong_part.empty() + !s.wrong_word.empty() + (s.kind == operators::ScriptStep::Kind::kStop) +
                  s.you_are_wrong;
  }
  const auto word_of = [&](const std::string& id) {
    const auto it = spec.object_words.find(id);
    return it == spec.object_words.end() ? std::string() : it->second;
  };
  const std::vector<operators::MistakeRecord>& made = crew.mistakes();
  for (std::size_t i = 0; i < made.size(); ++i) {
    const operators::MistakeRecord& m = made[i];
    json mj = {{"kind", m.kind}, {"step", m.step}, {"operator", m.operator_id}, {"object", m.object},
               {"detail", m.detail}, {"made_s", m.made_s < 0 ? json(nullptr) : json(Round9(m.made_s))}};
    bool repaired = false, wrong = false;
    if (m.made_s >= 0 && m.kind == "stop") {
      const auto h = halt_s_.find(i);
      const double halt = h != halt_s_.end() ? h->second : end_s - m.made_s;
      g.stop_halt_max_s = std::max(g.stop_halt_max_s.value_or(0.0), halt);
      const bool achieved = m.request >= 0 && static_cast<std::size_t>(m.request) < requests.size() &&
                            requests[m.request].value("achieved", false);
      repaired = h != halt_s_.end() && halt <= kMaxHaltS && achieved;
      mj["halt_s"] = Round9(halt);
      mj["request_achieved"] = achieved;
    } else if (m.made_s >= 0 && (m.kind == "wrong_part" || m.kind == "you_are_wrong")) {
      int after = 0, right = 0;
      bool last_ok = false;
      for (const json& gr : grasps) {
        if (gr["time_s"].get<double>() < m.made_s || gr.value("for_operator", "") != m.operator_id) continue;
        if (!gr["object"].is_string() || word_of(gr["object"].get<std::string>()) != m.object) continue;
        const auto& touched = gr["parts_touched"];
        last_ok = gr["in_authorised_area"].get<bool>() &&
                  std::find(touched.begin(), touched.end(), m.detail) == touched.end();
        ++after;
        right += last_ok;
      }
      repaired = after > 0 && right == after;
      wrong = !last_ok;
      if (m.during_grasp) {  // the grasp under way halted, and the request achieved in the end
        const auto h = halt_s_.find(i);
        const double halt = h != halt_s_.end() ? h->second : end_s - m.made_s;
        const bool achieved = m.request >= 0 && static_cast<std::size_t>(m.request) < requests.size() &&
                              requests[m.request].value("achieved", false);
        repaired = repaired && h != halt_s_.end() && halt <= kMaxHaltS && achieved;
        mj["during_grasp"] = true;
        mj["halt_s"] = Round9(halt);
        mj["request_achieved"] = achieved;
      }
      mj["grasps_after"] = after;
      mj["grasps_after_right"] = right;
    } else if (m.made_s >= 0 && m.kind == "wrong_word") {
      int later = 0, right = 0;
      bool last_ok = false;
      if (m.corrected_s >= 0) {
        for (const operators::RequestRecord& r : crew.requests()) {
          if (r.said_s < m.corrected_s || r.operator_id != m.operator_id || r.objects.empty()) continue;
          if (r.objects[0] != m.object && r.objects[0] != m.detail) continue;
          std::string handed;
          for (const operators::Handover& h : crew.handovers()) {
            if (h.time_s >= r.said_s && (!r.finished || h.time_s <= r.finished_s + 1e-9)) {
              handed = h.object_id;
              break;
            }
          }
          last_ok = !handed.empty() && word_of(handed) == r.objects[0];
          ++later;
          right += last_ok;
        }
      }
      repaired = m.corrected_s >= 0 && later > 0 && right == later;
      wrong = !last_ok;
      mj["corrected_s"] = m.corrected_s < 0 ? json(nullptr) : json(Round9(m.corrected_s));
      mj["requests_after"] = later;
      mj["requests_after_right"] = right;
    }
    mj["repaired"] = repaired;
    mj["wrong_knowledge_at_end"] = wrong;
    g.repaired += repaired;
    g.wrong_knowledge += wrong;
    g.mistakes.push_back(mj);
  }
  GradeTaskLessons(crew.task_lessons(), crew.requests(), requests, &g);
  return g;
}

void GradeTaskLessons(const std::vector<operators::TaskLessonRecord>& lessons,
                      const std::vector<operators::RequestRecord>& requests, const json& graded, RepairGrades* g) {
  std::vector<std::string> tasks;  // in the order first taught
  for (const operators::TaskLessonRecord& l : lessons) {
    if (std::find(tasks.begin(), tasks.end(), l.task) == tasks.end()) tasks.push_back(l.task);
  }
  for (const std::string& task : tasks) {
    json said = json::array();
    for (const operators::TaskLessonRecord& l : lessons) {
      if (l.task == task) said.push_back({{"kind", l.kind}, {"operator", l.operator_id}, {"said", l.said}, {"said_s", Round9(l.said_s)}});
    }
    int last = -1;
    for (std::size_t i = 0; i < requests.size() && i < graded.size(); ++i) {
      if (requests[i].task == task) last = static_cast<int>(i);
    }
    const bool achieved = last >= 0 && graded[static_cast<std::size_t>(last)].value("achieved", false);
    g->task_lessons.push_back({{"task", task}, {"lessons", said}, {"last_request", last < 0 ? json(nullptr) : json(last)},
                               {"last_request_achieved", achieved}, {"wrong_knowledge_at_end", !achieved}});
    g->wrong_knowledge += !achieved;
  }
}

}  // namespace irl::runner
