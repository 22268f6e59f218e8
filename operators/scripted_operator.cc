#include "operators/scripted_operator.h"

#include "sim/ground_truth.h"

namespace irl::operators {

ScriptedOperator::ScriptedOperator(std::string id, PickRequest request)
    : id_(std::move(id)), request_(std::move(request)) {}

io::Heard ScriptedOperator::Tick(double now_s, const sim::World& world, const sim::SimState& state) {
  io::Heard heard;
  if (instructed_ || now_s + 1e-9 < request_.at_s) return heard;
  const int obj = world.ObjectIndex(request_.object_id);
  if (obj < 0) return heard;
  const std::string& model = world.spec().objects.at(obj).model.model;
  io::Instruction ins;
  ins.verb = "pickup";
  ins.object = model;
  graspable_ = sim::GraspForPart(world, state, obj, request_.part, &ins.grasp, &part_width_m_);
  ins.has_grasp = true;
  grasp_ = ins.grasp;
  heard.instructions.push_back(ins);
  io::Speech s;
  s.speaker = "operator:" + id_;
  s.text = "pick up the " + model + " by the " + request_.part;
  s.confidence = 1.0;
  s.time_s = now_s;
  heard.speech.push_back(s);
  instructed_ = true;
  instructed_at_s_ = now_s;
  return heard;
}

void ScriptedOperator::Hear(const std::vector<io::Speech>&) {}

}  // namespace irl::operators
