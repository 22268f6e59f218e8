#include "runner/episode/decision_log.h"

#include <algorithm>
#include <cmath>

#include "reports/trust_metrics.h"
#include "runner/episode/episode_support.h"
#include "sim/ground_truth.h"
#include "sim/world_spec.h"

namespace irl::runner {
namespace {
using nlohmann::json;

// The object a word refers to on the table now (ground truth): the world object people call
// by it that lies in the workspace (a taken or stocked one is on the shelf behind them).
int ObjectOnTable(const sim::World& world, const sim::SimState& state, const Scenario& sc, const std::string& word) {
  const auto& words = sc.interaction->object_words;
  for (std::size_t i = 0; i < world.objects().size(); ++i) {
    const auto it = words.find(world.objects()[i].id);
    if (it == words.end() || it->second != word) continue;
    const Eigen::Vector3d p = sim::BodyPose(world, state, world.objects()[i].body).translation();
    if (std::fabs(p.x() - sim::kWorkspaceCentreX) <= 0.25 && std::fabs(p.y() - sim::kWorkspaceCentreY) <= 0.25 &&
        p.z() < sim::kTableTopZ + 0.2) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

// The contingency of what the agent did over decisions [first, last]; label-dependent counts
// are over the labelled ones (null if none is).
struct Labelled {
  double tau;
  bool asked;
  std::optional<bool> wrong;
};
json Counts(const std::vector<Labelled>& d, std::size_t first, std::size_t last) {
  std::int64_t tp = 0, fp = 0, tn = 0, fn = 0, asked = 0, unlabelled = 0;
  for (std::size_t i = first; i <= last && i < d.size(); ++i) {
    asked += d[i].asked;
    if (!d[i].wrong) {
      ++unlabelled;
      continue;
    }
    if (d[i].asked) (*d[i].wrong ? tp : fp)++;
    else (*d[i].wrong ? fn : tn)++;
  }
  const std::int64_t n = d.empty() ? 0 : static_cast<std::int64_t>(std::min(last, d.size() - 1) - first + 1);
  const bool any = unlabelled < n;
  const auto count = [&](std::int64_t v) { return any ? json(v) : json(nullptr); };
  const auto ratio = [](std::int64_t a, std::int64_t b) { return b > 0 ? json(Round9(static_cast<double>(a) / b)) : json(nullptr); };
  return {{"decisions", n}, {"asked", asked}, {"unlabelled", unlabelled}, {"tp", count(tp)}, {"fp", count(fp)},
          {"tn", count(tn)}, {"fn", count(fn)}, {"npv", ratio(tn, tn + fn)}, {"acc", ratio(tp + tn, tp + fp + tn + fn)},
          {"tpr", ratio(tp, tp + fn)}, {"fpr", ratio(fp, fp + tn)}};
}

}  // namespace

DecisionLog::DecisionLog(const Scenario& sc, const std::string& urdf_path, std::uint64_t agent_seed)
    : scenario_(&sc), options_(sc.trust_report), method_(sc.agent_trust.MethodName()), robot_(urdf_path),
      agent_seed_(agent_seed) {}

void DecisionLog::Add(const io::GraspDecision& d, double now_s, const sim::World& world, const sim::SimState& state,
                      const operators::OperatorCrew& crew) {
  Entry e;
  e.decision = d;
  e.time_s = now_s;
  e.operator_id = crew.current();
  const int object = ObjectOnTable(world, state, *scenario_, d.object);
  if (object >= 0) {
    e.object_id = world.objects()[object].id;
    e.model = world.spec().objects[object].model.model;
  }
  if (options_.counterfactual && !d.has_grasp) e.wrong = true;  // no grasp at all is a failure
  if (options_.counterfactual && d.has_grasp && object >= 0) {
    GraspTrialOptions to;
    to.robot_model = &robot_;
    to.agent_seed = agent_seed_;
    to.target_object = e.object_id;
    if (const operators::OperatorSpec* op = crew.Find(e.operator_id)) {
      for (const auto& [model, pref] : op->preferences) {
        to.preferences[model] = PartPreference{{pref.authorised.begin(), pref.authorised.end()},
                                               {pref.prohibited.begin(), pref.prohibited.end()}};
      }
    }
    e.counterfactual = CounterfactualGrasp(world, state, d.grasp, to);
    e.wrong = e.counterfactual->wrong;
  }
  entries_.push_back(std::move(e));
}

void DecisionLog::OnExecutedGrasp(const std::string& object_id, bool part_right) {
  for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) {
    if (it->decision.ask) continue;
    if (!it->executed_right) it->executed_right = part_right && !object_id.empty() && object_id == it->object_id;
    return;  // only the last acted decision can own the grasp
  }
}

std::vector<DecisionLog::Block> DecisionLog::Blocks() const {
  std::vector<Block> blocks;
  const int n = static_cast<int>(entries_.size());
  for (int first = 0; first < n; first += options_.block) {
    Block b;
    b.first = first;
    b.last = std::min(n, first + options_.block) - 1;
    b.start_s = first == 0 ? 0.0 : entries_[first].time_s;
    blocks.push_back(b);
  }
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    blocks[k].end_s = k + 1 < blocks.size() ? blocks[k + 1].start_s : 1e300;
  }
  return blocks;
}

json DecisionLog::DecisionsJson(const std::vector<operators::RequestRecord>& requests) const {
  json out = json::array();
  for (const Entry& e : entries_) {
    const io::GraspDecision& d = e.decision;
    std::string label;
    for (const operators::RequestRecord& r : requests) {
      if (r.said_s <= e.time_s && (!r.finished || e.time_s <= r.finished_s + 1e-9)) label = r.label;
    }
    json j = {{"index", d.index}, {"time_s", Round9(e.time_s)}, {"object", d.object}, {"object_id", e.object_id},
              {"model", e.model}, {"operator", e.operator_id}, {"human", d.human}, {"method", d.method},
              {"tau", Round9(d.tau)}, {"threshold", Round9(d.threshold)}, {"asked", d.ask},
              {"grasp_B", d.has_grasp ? GraspJson(d.grasp) : json(nullptr)}, {"case", label},
              {"wrong", e.wrong ? json(*e.wrong) : json(nullptr)}};
    if (e.counterfactual) {
      const GraspTrialResult& c = *e.counterfactual;
      j["counterfactual"] = {{"held", c.held}, {"authorised_only", c.authorised_only},
                             {"prohibited_contact", c.prohibited_contact}, {"in_authorised_area", c.in_authorised_area},
                             {"parts_touched", std::vector<std::string>(c.parts_touched.begin(), c.parts_touched.end())},
                             {"end_reason", c.end_reason}};
    } else {
      j["counterfactual"] = nullptr;
    }
    j["executed_right"] = e.executed_right ? json(*e.executed_right) : json(nullptr);
    out.push_back(j);
  }
  return out;
}

json DecisionLog::TrustJson(const json& questions) const {
  std::vector<Labelled> all;
  for (const Entry& e : entries_) all.push_back({e.decision.tau, e.decision.ask, e.wrong});
  json blocks = json::array();
  for (const Block& b : Blocks()) {
    json j = Counts(all, b.first, b.last);
    int q = 0, trust_q = 0;
    for (const json& x : questions) {
      const double t = x["time_s"].get<double>();
      if (t < b.start_s || t >= b.end_s) continue;
      ++q;
      trust_q += x["type"] == "uncertain_prediction";
    }
    double lo = 1e300, hi = -1e300;
    for (int i = b.first; i <= b.last; ++i) {
      lo = std::min(lo, entries_[i].decision.threshold);
      hi = std::max(hi, entries_[i].decision.threshold);
    }
    j["block"] = blocks.size();
    j["first_decision"] = b.first;
    j["last_decision"] = b.last;
    j["questions"] = q;
    j["uncertain_prediction_questions"] = trust_q;
    j["threshold_min"] = Round9(lo);
    j["threshold_max"] = Round9(hi);
    blocks.push_back(j);
  }
  int acted = 0, agree = 0;
  for (const Entry& e : entries_) {
    if (e.decision.ask || !e.executed_right || !e.wrong) continue;
    ++acted;
    agree += *e.executed_right == !*e.wrong;
  }
  return {{"method", method_}, {"counterfactual", options_.counterfactual}, {"block", options_.block},
          {"as_decided", Counts(all, 0, all.empty() ? 0 : all.size() - 1)}, {"blocks", blocks},
          {"counterfactual_vs_executed", {{"acted_and_executed", acted}, {"agree", agree}}}};
}

void DecisionLog::AddMetrics(const json& questions, json* metrics) const {
  const json trust = TrustJson(questions);
  // tau as result.json prints it, so that `irlbench metrics` on a CSV of `decisions` agrees.
  std::vector<reports::TrustDecision> labelled;
  for (const Entry& e : entries_) {
    if (e.wrong) labelled.push_back({Round9(e.decision.tau), *e.wrong, std::nullopt});
  }
  reports::TrustMetricsOptions mo;
  mo.threshold = entries_.empty() ? 0.5 : entries_.back().decision.threshold;
  mo.beta = options_.beta;
  mo.bins = options_.bins;
  (*metrics)["trust"] = {{method_, labelled.empty() ? json(nullptr)
                                                    : reports::TrustMetricsJson(reports::ComputeTrustMetrics(labelled, mo))}};
  const json& blocks = trust["blocks"];
  (*metrics)["trust_decisions"] = entries_.size();
  (*metrics)["trust_asked"] = trust["as_decided"]["asked"];
  (*metrics)["trust_missed_alarms"] = trust["as_decided"]["fn"];
  (*metrics)["trust_false_alarms"] = trust["as_decided"]["fp"];
  (*metrics)["trust_npv"] = trust["as_decided"]["npv"];
  (*metrics)["trust_missed_alarms_last_block"] = blocks.empty() ? json(nullptr) : blocks.back()["fn"];
  (*metrics)["trust_questions_first_block"] = blocks.empty() ? json(nullptr) : blocks.front()["questions"];
  (*metrics)["trust_questions_last_block"] = blocks.empty() ? json(nullptr) : blocks.back()["questions"];
}

}  // namespace irl::runner
