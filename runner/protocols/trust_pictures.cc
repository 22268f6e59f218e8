#include "runner/protocols/trust_pictures.h"

#include <cstdio>

#include "runner/episode/decision_picture.h"

namespace irl::runner::protocol_detail {
namespace {

std::string Text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string Where(const json& a) {
  std::string s = a.contains("subset") ? "subset " + Text(a["subset"]) : "";
  if (a.contains("pose") && a["pose"].is_object()) {
    const json& p = a["pose"];
    s += (s.empty() ? "" : ", ") + std::string("pose x ") + Text(p.value("x", json())) + ", y " +
         Text(p.value("y", json())) + ", yaw " + Text(p.value("yaw_deg", json()));
  }
  return s;
}

}  // namespace

std::string TrustPictureCaption(const std::string& failure_kind, bool wrong, const json& attempt, const json& tau) {
  std::string s = wrong ? "wrong" + (failure_kind.empty() ? std::string() : " (" + failure_kind + ")") : "good";
  const std::string where = Where(attempt);
  if (!where.empty()) s += ": " + where;
  std::string taus;
  if (tau.is_object()) {
    for (auto it = tau.begin(); it != tau.end(); ++it) {
      if (!it.value().is_number()) continue;
      char b[32];
      std::snprintf(b, sizeof b, "%.3g", it.value().get<double>());
      taus += (taus.empty() ? "" : ", ") + it.key() + " " + b;
    }
  }
  if (!taus.empty()) s += "; \xCF\x84 " + taus;
  return s;
}

bool TrustPictures::Wants(const std::string& subset, bool wrong) const {
  if (wrong) return true;
  const auto it = good_.find(subset);
  return (it == good_.end() ? 0 : it->second) < good_per_subset_;
}

void TrustPictures::Offer(const Attempt& a, const learning::PipelineGrasp& run, const learning::GripperFrame& frame,
                          const json& tau) {
  const bool wrong = !(a.in_authorised && !a.prohibited);
  const std::string subset = a.j.contains("subset") ? Text(a.j["subset"]) : "";
  if (!Wants(subset, wrong)) return;
  if (!wrong) ++good_[subset];
  const std::string kind = wrong ? "failure" : "success";
  const std::string caption = TrustPictureCaption(a.failure_kind, wrong, a.j, tau);
  char top[48];
  std::snprintf(top, sizeof top, " (top %.0f mm)", 1e3 * GripperFrameTop(frame) * height_scale_m_);
  pictures_.push_back({{"kind", kind}, {"frame", true}, {"caption", "gripper frame" + std::string(top) + ", " + caption},
                       {"src", GripperFrameDataUri(frame)}});
  if (wrong) {
    pictures_.push_back({{"kind", kind}, {"caption", "I, L, G of the same decision (" + Where(a.j) + ")"},
                         {"src", DecisionPictureDataUri(PictureInput(run, demonstration_))}});
  }
}

}  // namespace irl::runner::protocol_detail
