#include "agent/motion/bin_clearer.h"

#include <algorithm>
#include <utility>

#include "agent/geometry/kinematics.h"
#include "agent/learning/bin_rotation.h"
#include "agent/motion/drop_zone.h"
#include "agent/perception/heap_measures.h"

namespace irl::agent {
namespace {

GraspExecutorOptions BinGraspOptions(const BinLayout& bin) {
  GraspExecutorOptions g;
  g.table_z_B = bin.floor_z_B;
  g.lift_height_m = bin.wall_height_m + 0.08;  // the held part clears the walls on the way out
  return g;
}

}  // namespace

BinClearer::BinClearer(const geometry::RobotModel& model, const io::JointVector& observation_joints, BinLayout bin,
                       learning::BinQLearner& learner, BinClearerOptions options)
    : model_(model),
      q_observe_(observation_joints),
      bin_(bin),
      learner_(learner),
      options_(std::move(options)),
      motor_(model, BinGraspOptions(bin), options_.motor),
      push_(model, bin, options_.push) {
  map_spec_.centre_B = bin.centre_B;
  map_spec_.floor_z_B = bin.floor_z_B;
  map_spec_.cells = learner.options().map_cells;
  map_spec_.pixel_m = learner.options().map_pixel_m;
}

void BinClearer::Start(const io::Observation& obs) {
  motor_.Hold(obs);
  command_ = motor_.command();
  moves_.clear();
  last_map_.reset();
  saw_empty_ = false;
  ToObservation(obs);
}

void BinClearer::ToObservation(const io::Observation& obs) {
  if (pushing_) {
    motor_.Hold(obs);  // take over from the push executor at the measured joints
    pushing_ = false;
  }
  motor_.MoveJoints(q_observe_, obs, "to_observe");
  stage_ = Stage::kToObserve;
}

void BinClearer::Observe(const io::Observation& obs) {
  const Eigen::Isometry3d X_BC = geometry::ForwardKinematics(model_, obs.joints.position, geometry::Frame::kWristCamera);
  perception::Heightmap map = perception::HeightmapFromDepth(obs.wrist, X_BC, map_spec_);
  const bool empty = perception::HeapBlobs(map).empty();
  if (last_map_ && !moves_.empty()) {
    BinMove& m = moves_.back();
    m.dispersion_before_m = perception::Dispersion(*last_map_);
    m.dispersion_after_m = perception::Dispersion(map);
    m.image_changed = perception::ImageChanged(*last_map_, map);
    if (m.outcome == "grasp_held") {
      m.reward = options_.grasp_reward;
    } else if (m.outcome == "push") {
      const bool rewarded = options_.reward == BinPushReward::kDispersion
                                ? m.dispersion_after_m > m.dispersion_before_m + options_.min_dispersion_gain_m
                                : m.image_changed;
      m.reward = rewarded ? options_.push_reward : 0.0;
    }
    m.terminal = empty;
    const bool changed = m.outcome == "grasp_held" || m.image_changed;
    m.bootstrapped = !empty && (options_.future == BinFutureTerm::kAlways || changed);
    if (options_.learn) m.loss = learner_.Learn(last_map_->height_m, m.action, m.reward, map.height_m, !m.bootstrapped);
  }
  last_map_ = std::move(map);
  if (empty) saw_empty_ = true;
  if (empty || static_cast<int>(moves_.size()) >= options_.max_moves) {
    stage_ = Stage::kDone;
    return;
  }
  StartMove(obs);
}

void BinClearer::StartMove(const io::Observation& obs) {
  BinMove m;
  m.action = learner_.Choose(last_map_->height_m, options_.explore);
  double dx = 0.0, dy = 0.0;
  learner_.QCellOffset(m.action.row, m.action.col, &dx, &dy);
  m.at_B = bin_.centre_B + Eigen::Vector2d(dx, dy);
  if (m.action.primitive == learning::BinPrimitive::kPush) {
    push_.Start({m.at_B.x(), m.at_B.y(), m.action.rotation}, obs, motor_.command().position);
    pushing_ = true;
    stage_ = Stage::kPush;
  } else {
    // The highest point of the 3 x 3 Q cells about the grasp (2 * 3 heightmap cells a side).
    float top = 0.0f;
    int r = 0, c = 0;
    if (last_map_->CellOf(m.at_B, &r, &c)) {
      const int n = last_map_->spec.cells;
      for (int i = std::max(0, r - 3); i <= std::min(n - 1, r + 2); ++i)
        for (int j = std::max(0, c - 3); j <= std::min(n - 1, c + 2); ++j) top = std::max(top, last_map_->at(i, j));
    }
    const double z = bin_.floor_z_B + std::max(0.0, top - options_.grasp_depth_m);
    motor_.Grasp({m.at_B.x(), m.at_B.y(), z, learning::BinRotationAngle(m.action.rotation)}, obs);
    stage_ = Stage::kGrasp;
  }
  moves_.push_back(m);
}

io::ArmCommand BinClearer::Tick(const io::Observation& obs) {
  switch (stage_) {
    case Stage::kIdle:
    case Stage::kDone:
      break;
    case Stage::kToObserve:
      command_ = motor_.Tick(obs);
      if (!motor_.Busy()) stage_ = Stage::kLook;
      break;
    case Stage::kLook:
      command_ = motor_.Tick(obs);
      if (obs.wrist.valid()) Observe(obs);
      break;
    case Stage::kPush:
      command_ = push_.Tick(obs);
      if (push_.Done()) {
        moves_.back().outcome = push_.Failed() ? "push_failed" : "push";
        ToObservation(obs);
      }
      break;
    case Stage::kGrasp:
      command_ = motor_.Tick(obs);
      if (!motor_.Busy()) {
        const auto& report = motor_.grasp_report();
        if (motor_.failed() || !report) {
          moves_.back().outcome = "grasp_failed";
        } else {
          moves_.back().outcome = report->sensed_success ? "grasp_held" : "grasp_empty";
        }
        if (moves_.back().outcome == "grasp_held" && motor_.MoveTcp(DropToolPose(bin_, report->grasp.theta), obs, "to_drop_zone")) {
          stage_ = Stage::kToDrop;
        } else {
          motor_.Gripper(0.0, obs);
          stage_ = Stage::kOpen;
        }
      }
      break;
    case Stage::kToDrop:
      command_ = motor_.Tick(obs);
      if (!motor_.Busy()) {
        motor_.Gripper(0.0, obs);
        stage_ = Stage::kOpen;
      }
      break;
    case Stage::kOpen:
      command_ = motor_.Tick(obs);
      if (!motor_.Busy()) ToObservation(obs);
      break;
  }
  return command_;
}

std::string BinClearer::Phase() const {
  switch (stage_) {
    case Stage::kIdle: return "idle";
    case Stage::kToObserve: return "to_observe";
    case Stage::kLook: return "look";
    case Stage::kPush: return "push:" + push_.Phase();
    case Stage::kGrasp: return motor_.Phase();
    case Stage::kToDrop: return "to_drop_zone";
    case Stage::kOpen: return "open";
    case Stage::kDone: return "done";
  }
  return "?";
}

}  // namespace irl::agent
