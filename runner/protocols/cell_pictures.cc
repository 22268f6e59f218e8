#include "runner/protocols/cell_pictures.h"

#include "runner/episode/decision_picture.h"

namespace irl::runner::protocol_detail {
namespace {

// "x 0.05, y -0.03, yaw 90", "layout 2, cup" or "": where the attempt was, from its JSON.
std::string Where(const json& a) {
  const auto text = [](const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); };
  std::string s = a.contains("subset") ? "subset " + text(a["subset"]) + ", " : "";
  if (a.contains("pose") && a["pose"].is_object()) {
    const json& p = a["pose"];
    s += "pose x " + text(p.value("x", json())) + ", y " + text(p.value("y", json())) + ", yaw " +
        text(p.value("yaw_deg", json()));
  } else if (a.contains("layout")) {
    s += "layout " + text(a["layout"]) + (a.contains("target") ? ", " + text(a["target"]) : "");
  }
  if (a.contains("training_seed")) s += (s.empty() ? "" : ", ") + std::string("training seed ") + text(a["training_seed"]);
  return s;
}

}  // namespace

void CellPictures::Offer(const Attempt& a, const learning::PipelineGrasp& run) {
  const bool ok = a.failure_kind.empty();
  std::optional<json>& slot = ok ? success_ : failure_;
  if (slot) return;
  const std::string where = Where(a.j);
  const std::string caption = (ok ? "success: grasp in the authorised area" : "first failure: " + a.failure_kind) +
                              (where.empty() ? "" : " (" + where + ")");
  slot = json{{"kind", ok ? "success" : "failure"},
              {"caption", caption},
              {"src", DecisionPictureDataUri(PictureInput(run, demonstration_))}};
}

json CellPictures::Pictures() const {
  json out = json::array();
  if (success_) out.push_back(*success_);
  if (failure_) out.push_back(*failure_);
  return out;
}

}  // namespace irl::runner::protocol_detail
