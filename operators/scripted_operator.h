// A scripted virtual operator. A human knows what they want, so operators may read ground
// truth (DESIGN.md §2); the agent never does.
//
// For the pick-by-part smoke scenario the operator, at instruct_at_s, says "pick up the
// <model>" and hands the agent the grasp of the named part: a stand-in, named as such, for
// the demonstration-learned affordance (interaction scenarios and protocols).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/io/types.h"
#include "sim/world.h"

namespace irl::operators {

struct PickRequest {
  std::string object_id;
  std::string part;
  double at_s = 1.0;
};

class ScriptedOperator {
 public:
  ScriptedOperator(std::string id, PickRequest request);

  // Called once per control tick after the agent; returns what the agent will hear next tick.
  io::Heard Tick(double now_s, const sim::World& world, const sim::SimState& state);

  // What the operator heard from the robot (transcript).
  void Hear(const std::vector<io::Speech>& speech);

  bool instructed() const { return instructed_; }
  double instructed_at_s() const { return instructed_at_s_; }
  const io::Grasp& given_grasp() const { return grasp_; }
  double part_width_m() const { return part_width_m_; }
  bool part_graspable() const { return graspable_; }

 private:
  std::string id_;
  PickRequest request_;
  bool instructed_ = false;
  double instructed_at_s_ = 0.0;
  io::Grasp grasp_;
  double part_width_m_ = 0.0;
  bool graspable_ = false;
};

}  // namespace irl::operators
