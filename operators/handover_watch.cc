// OperatorCrew: the hand-overs. A person takes an object the robot releases within reach of one of
// their hands (ground truth: the pads' contacts and the bodies' poses in W, metres), records the
// hand-over against their dominant hand and puts the object on a shelf behind them.
#include "operators/operator_crew.h"

#include <string>
#include <vector>

#include "sim/ground_truth.h"
#include "sim/state_edit.h"
#include "sim/world_spec.h"

namespace irl::operators {
namespace {

constexpr double kHandReachM = 0.12;  // a released object this close to a hand is taken (+ 5 cm slack)

}  // namespace

void OperatorCrew::WatchHandover(double now_s, const sim::World& world, sim::SimState& state) {
  const std::size_t n = world.objects().size();
  EnsureObjectState(world);
  std::vector<int> touched(n, 0);
  for (const sim::PadContact& c : sim::PadContacts(world, state)) {
    if (c.object >= 0 && static_cast<std::size_t>(c.object) < n) touched[c.object] = 1;
  }
  const OperatorSpec* op = Find(current_);
  const Eigen::Vector3d tcp = sim::SitePose(world, state, world.tcp_site()).translation();
  for (std::size_t i = 0; i < n && op; ++i) {
    if (taken_[i] || !pad_contact_[i] || touched[i]) continue;
    // Released this tick: is it within reach of a hand?
    const Eigen::Vector3d p = sim::BodyPose(world, state, world.objects()[i].body).translation();
    double best = 1e9;
    std::string hand;
    Eigen::Vector3d palm[2];
    const char* sides[2] = {"left", "right"};
    for (int k = 0; k < 2; ++k) {
      const std::string body = std::string("operator_") + sides[k] + "_hand";
      palm[k] = sim::GetMocapPose(world, state, body).translation() + Eigen::Vector3d(0, 0, io::kHandoverAboveHandM);
      const double d = (p - palm[k]).norm();
      if (d < best) {
        best = d;
        hand = sides[k];
      }
    }
    if (best > kHandReachM + 0.05) continue;
    const int intended = op->dominant_hand == "left" ? 0 : 1;
    Handover h;
    h.time_s = now_s;
    h.operator_id = op->id;
    h.object_id = world.objects()[i].id;
    h.hand = hand;
    h.intended_hand = op->dominant_hand;
    h.error_m = (tcp - palm[intended]).norm();
    h.other_hand_error_m = (tcp - palm[1 - intended]).norm();
    handovers_.push_back(h);
    // The person takes it: out of the cell, on a shelf behind them.
    taken_[i] = true;
    ToShelf(world, state, i);
  }
  pad_contact_ = touched;
}

}  // namespace irl::operators
