// The simulated cell. MuJoCo's split of a constant mjModel from a scratch mjData:
// World is constant once built (compiled model, spec, element ids); SimState is everything
// that changes while an episode runs (mjData, counters). Stepping is by free functions.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "sim/io/types.h"
#include "sim/world_spec.h"

namespace irl::sim {

// Element ids of one object instance.
struct ObjectIds {
  std::string id;
  int body = -1;
  int qpos_adr = -1;                // free joint: x y z qw qx qy qz
  std::vector<int> part_geoms;      // parallel to model.parts
  std::vector<std::string> part_names;
};

class World {
 public:
  // Builds the MJCF from spec and compiles it. Throws SimError with MuJoCo's message.
  static std::unique_ptr<const World> Create(const WorldSpec& spec);
  // Compiles already-assembled MJCF text (replay of a recording). Spec holds no objects; its
  // robot_mjcf_path (if set) locates the assets whose tags/ textures the MJCF may name.
  static std::unique_ptr<const World> FromXml(const std::string& xml, const WorldSpec& spec);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const mjModel* model() const { return model_; }
  const WorldSpec& spec() const { return spec_; }
  const std::string& xml() const { return xml_; }

  // Ids.
  const std::array<int, io::kArmDof>& arm_qpos_adr() const { return arm_qpos_adr_; }
  const std::array<int, io::kArmDof>& arm_dof_adr() const { return arm_dof_adr_; }
  const std::array<int, io::kArmDof>& arm_actuators() const { return arm_actuators_; }
  int gripper_actuator() const { return gripper_actuator_; }
  int left_finger_qpos_adr() const { return left_finger_qpos_; }
  int right_finger_qpos_adr() const { return right_finger_qpos_; }
  int left_pad_geom() const { return left_pad_; }
  int right_pad_geom() const { return right_pad_; }
  int wrist_camera() const { return wrist_camera_; }
  int scene_camera() const { return scene_camera_; }
  int base_body() const { return base_body_; }
  int flange_site() const { return flange_site_; }
  int tcp_site() const { return tcp_site_; }
  const std::vector<ObjectIds>& objects() const { return objects_; }
  int ObjectIndex(const std::string& id) const;  // -1 if absent

  // Image size of both cameras (the model's offscreen buffer) and the wrist intrinsics.
  int image_width() const { return model_->vis.global.offwidth; }
  int image_height() const { return model_->vis.global.offheight; }
  io::Intrinsics CameraIntrinsics(int camera_id) const;

 private:
  World() = default;
  void ResolveIds();

  mjModel* model_ = nullptr;
  WorldSpec spec_;
  std::string xml_;
  std::array<int, io::kArmDof> arm_qpos_adr_{};
  std::array<int, io::kArmDof> arm_dof_adr_{};
  std::array<int, io::kArmDof> arm_actuators_{};
  int gripper_actuator_ = -1;
  int left_finger_qpos_ = -1, right_finger_qpos_ = -1;
  int left_pad_ = -1, right_pad_ = -1;
  int wrist_camera_ = -1, scene_camera_ = -1;
  int base_body_ = -1, flange_site_ = -1, tcp_site_ = -1;
  std::vector<ObjectIds> objects_;
};

// The mutable part of the simulation. Owns its mjData.
class SimState {
 public:
  explicit SimState(const World& world);
  ~SimState();
  SimState(const SimState&) = delete;
  SimState& operator=(const SimState&) = delete;
  // A full copy (mj_copyData, counters included): counterfactual execution on a copy of the
  // state. `world` must be the World this state was made for. Stepping the copy gives
  // bit-identically what stepping this state would; this state is not touched.
  std::unique_ptr<SimState> Clone(const World& world) const;

  mjData* data() { return data_; }
  const mjData* data() const { return data_; }
  std::int64_t tick = 0;             // control ticks done
  int physics_warnings = 0;          // MuJoCo warnings raised by this state's steps
  bool diverged = false;             // a bad qpos/qvel/qacc was detected
  int warning_sum = 0;               // MuJoCo's own counters at the last step

 private:
  SimState() = default;
  mjData* data_ = nullptr;
};

// Names of the joints in order, for messages and the recording.
extern const std::array<const char*, io::kArmDof> kArmJointNames;

// Applies the agent's command: joint position targets (clipped to the ctrlrange) and the
// gripper closing fraction (clipped to [0, 1]).
void ApplyCommand(const World& world, SimState& state, const io::ArmCommand& command);

// Advances n physics steps (the robot controller adds gravity compensation, as UR's
// firmware does: the arm's bias forces are fed forward each step). Counts warnings.
void Step(const World& world, SimState& state, int n);

// One control tick: n = spec().physics_steps_per_tick steps, tick += 1.
void StepTick(const World& world, SimState& state);

// Updates positions of bodies, geoms, cameras and lights from qpos and mocap (no dynamics):
// what rendering and ground truth read. Replay calls it on recorded states.
void RefreshKinematics(const World& world, SimState& state);

// Mocap bodies (operator hands, identity tags "tag:<operator>", fingertip markers
// "marker:thumb" / "marker:index"): index into mjData.mocap_pos, or -1 if `body` is not a
// mocap body of the model.
int MocapIndex(const World& world, const std::string& body);

// Sets a mocap body's pose in W (position in metres; q_W is normalised). Takes effect in
// geom and camera poses after RefreshKinematics (or the next step). Throws SimError if
// `body` is not a mocap body.
void SetMocapPose(const World& world, SimState& state, const std::string& body,
                  const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_W);

// The pose last set (X_W_body from mocap_pos / mocap_quat). Throws SimError like SetMocapPose.
Eigen::Isometry3d GetMocapPose(const World& world, const SimState& state, const std::string& body);

// Puts a mocap body back where the model has it at the start (props: parked out of view).
void ParkMocap(const World& world, SimState& state, const std::string& body);

// The robot's own proprioception (what a real UR + 2F-85 report).
io::JointState ReadJoints(const World& world, const SimState& state);

}  // namespace irl::sim
