#include "sim/world.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

#include "sim/sim_error.h"
#include "sim/world_builder.h"

namespace irl::sim {

const std::array<const char*, io::kArmDof> kArmJointNames = {
    "shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
    "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};

namespace {

constexpr std::array<const char*, io::kArmDof> kArmActuatorNames = {
    "shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"};
constexpr double kStroke = 0.085;         // m between the pads when open

[[noreturn]] void ThrowingError(const char* msg) { throw SimError(std::string("MuJoCo: ") + msg); }
// Warnings are counted per state from mjData.warning; the text is not printed (MuJoCo's
// default would append it to MUJOCO_LOG.TXT in the working directory).
void SilentWarning(const char*) {}

int RequireId(const mjModel* m, int type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw SimError(std::string("model has no element named '") + name + "'");
  return id;
}

// Puts a file into the VFS under `name`.
void AddToVfs(mjVFS* vfs, const std::string& name, const std::string& bytes) {
  if (mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(bytes.size())) != 0) {
    throw SimError("cannot allocate " + name + " in MuJoCo's VFS");
  }
  const int i = mj_findFileVFS(vfs, name.c_str());
  std::memcpy(vfs->filedata[i], bytes.data(), bytes.size());
}

// Compiles MJCF text through MuJoCo's virtual file system (nothing written to disk). The tag
// textures the MJCF names (file="aruco_4x4_50_<id>.png", no folder) are read from tag_dir.
mjModel* CompileXml(const std::string& xml, const std::filesystem::path& tag_dir) {
  InstallMujocoHandlers();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  std::set<std::string> textures;
  for (std::size_t pos = 0; (pos = xml.find("file=\"aruco_4x4_50_", pos)) != std::string::npos; ++pos) {
    const std::size_t start = pos + 6, end = xml.find('"', start);
    if (end != std::string::npos) textures.insert(xml.substr(start, end - start));
  }
  for (const std::string& t : textures) {
    const std::filesystem::path file = tag_dir / t;
    std::ifstream in(file, std::ios::binary);
    if (!in) {
      mj_deleteVFS(vfs.get());
      throw SimError(file.string() + ": tag texture not found (scripts/make_tags.sh writes assets/tags/; "
                     "a recording with tags replays with --assets pointing at the assets folder)");
    }
    std::ostringstream bytes;
    bytes << in.rdbuf();
    AddToVfs(vfs.get(), t, bytes.str());
  }
  const char* name = "irlbench_world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw SimError("cannot allocate the model in MuJoCo's VFS");
  }
  const int i = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1024] = {0};
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw SimError(std::string("MuJoCo could not compile the world: ") + error);
  return m;
}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = ThrowingError;
    mju_user_warning = SilentWarning;
  });
}

std::unique_ptr<const World> World::Create(const WorldSpec& spec) {
  std::unique_ptr<World> w(new World());
  w->spec_ = spec;
  w->xml_ = BuildWorldXml(spec);
  try {
    w->model_ = CompileXml(w->xml_, TagTextureDir(spec));
    w->ResolveIds();
  } catch (const SimError& e) {
    // Name the asset the user can fix; MuJoCo's line numbers are those of the assembled cell.
    throw SimError(spec.robot_mjcf_path + " (assembled with the cell and the scenario's objects): " + e.what());
  }
  return w;
}

std::unique_ptr<const World> World::FromXml(const std::string& xml, const WorldSpec& spec) {
  std::unique_ptr<World> w(new World());
  w->spec_ = spec;
  w->xml_ = xml;
  w->model_ = CompileXml(xml, spec.robot_mjcf_path.empty() ? std::filesystem::path() : TagTextureDir(spec));
  w->ResolveIds();
  return w;
}

World::~World() {
  if (model_) mj_deleteModel(model_);
}

void World::ResolveIds() {
  const mjModel* m = model_;
  for (int j = 0; j < io::kArmDof; ++j) {
    const int jid = RequireId(m, mjOBJ_JOINT, kArmJointNames[j]);
    arm_qpos_adr_[j] = m->jnt_qposadr[jid];
    arm_dof_adr_[j] = m->jnt_dofadr[jid];
    arm_actuators_[j] = RequireId(m, mjOBJ_ACTUATOR, kArmActuatorNames[j]);
  }
  gripper_actuator_ = RequireId(m, mjOBJ_ACTUATOR, "gripper");
  left_finger_qpos_ = m->jnt_qposadr[RequireId(m, mjOBJ_JOINT, "left_finger_joint")];
  right_finger_qpos_ = m->jnt_qposadr[RequireId(m, mjOBJ_JOINT, "right_finger_joint")];
  left_pad_ = RequireId(m, mjOBJ_GEOM, "left_pad");
  right_pad_ = RequireId(m, mjOBJ_GEOM, "right_pad");
  wrist_camera_ = RequireId(m, mjOBJ_CAMERA, "wrist");
  scene_camera_ = RequireId(m, mjOBJ_CAMERA, "scene");
  base_body_ = RequireId(m, mjOBJ_BODY, "base_link");
  flange_site_ = RequireId(m, mjOBJ_SITE, "flange");
  tcp_site_ = RequireId(m, mjOBJ_SITE, "tcp");
  objects_.clear();
  for (const ObjectInstance& obj : spec_.objects) {
    ObjectIds ids;
    ids.id = obj.id;
    ids.body = RequireId(m, mjOBJ_BODY, ObjectBodyName(obj.id).c_str());
    ids.qpos_adr = m->jnt_qposadr[m->body_jntadr[ids.body]];
    for (const PartModel& p : obj.model.parts) {
      ids.part_geoms.push_back(RequireId(m, mjOBJ_GEOM, PartGeomName(obj.id, p.name).c_str()));
      ids.part_names.push_back(p.name);
    }
    objects_.push_back(std::move(ids));
  }
}

int World::ObjectIndex(const std::string& id) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

io::Intrinsics World::CameraIntrinsics(int camera_id) const {
  io::Intrinsics k;
  k.width = image_width();
  k.height = image_height();
  const double fovy = model_->cam_fovy[camera_id] * M_PI / 180.0;
  k.fy = (k.height / 2.0) / std::tan(fovy / 2.0);
  k.fx = k.fy;  // square pixels
  // OpenCV convention: pixel centres at integer coordinates, so the optical axis, which
  // passes through the middle of the image, is at ((W-1)/2, (H-1)/2).
  k.cx = (k.width - 1) / 2.0;
  k.cy = (k.height - 1) / 2.0;
  return k;
}

SimState::SimState(const World& world) {
  const mjModel* m = world.model();
  data_ = mj_makeData(m);
  if (!data_) throw SimError("MuJoCo could not allocate mjData");
  const WorldSpec& spec = world.spec();
  for (int j = 0; j < io::kArmDof; ++j) {
    data_->qpos[world.arm_qpos_adr()[j]] = spec.initial_joints[j];
    data_->ctrl[world.arm_actuators()[j]] = spec.initial_joints[j];
  }
  data_->ctrl[world.gripper_actuator()] = 0.0;
  mj_forward(m, data_);  // fills qfrc_bias for the first step's gravity compensation
}

SimState::~SimState() {
  if (data_) mj_deleteData(data_);
}

std::unique_ptr<SimState> SimState::Clone(const World& world) const {
  std::unique_ptr<SimState> copy(new SimState());
  copy->data_ = mj_makeData(world.model());
  if (!copy->data_) throw SimError("MuJoCo could not allocate mjData");
  mj_copyData(copy->data_, world.model(), data_);
  copy->tick = tick;
  copy->physics_warnings = physics_warnings;
  copy->diverged = diverged;
  // MuJoCo's warning counters are copied with mjData: without this the copy's first step
  // would count every earlier warning again.
  copy->warning_sum = warning_sum;
  return copy;
}

void ApplyCommand(const World& world, SimState& state, const io::ArmCommand& command) {
  const mjModel* m = world.model();
  mjData* d = state.data();
  for (int j = 0; j < io::kArmDof; ++j) {
    const int a = world.arm_actuators()[j];
    double q = command.position[j];
    if (!std::isfinite(q)) q = d->ctrl[a];  // a NaN command holds the previous target
    d->ctrl[a] = std::clamp(q, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
  }
  double g = command.gripper_closing;
  if (!std::isfinite(g)) g = d->ctrl[world.gripper_actuator()];
  d->ctrl[world.gripper_actuator()] = std::clamp(g, 0.0, 1.0);
}

void Step(const World& world, SimState& state, int n) {
  const mjModel* m = world.model();
  mjData* d = state.data();
  const auto& dof = world.arm_dof_adr();
  for (int i = 0; i < n; ++i) {
    // Gravity compensation: the bias forces of the last forward pass (one step old).
    for (int j = 0; j < io::kArmDof; ++j) d->qfrc_applied[dof[j]] = d->qfrc_bias[dof[j]];
    mj_step(m, d);
    int sum = 0;
    for (int w = 0; w < mjNWARNING; ++w) sum += d->warning[w].number;
    if (sum != state.warning_sum) {
      // MuJoCo resets mjData (and its warning counters) on a bad qpos/qvel/qacc.
      state.physics_warnings += sum > state.warning_sum ? sum - state.warning_sum : sum;
      state.warning_sum = sum;
      if (d->warning[mjWARN_BADQPOS].number > 0 || d->warning[mjWARN_BADQVEL].number > 0 ||
          d->warning[mjWARN_BADQACC].number > 0) {
        state.diverged = true;
      }
    }
  }
}

void StepTick(const World& world, SimState& state) {
  Step(world, state, world.spec().physics_steps_per_tick);
  state.tick += 1;
}

void RefreshKinematics(const World& world, SimState& state) {
  const mjModel* m = world.model();
  mjData* d = state.data();
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_camlight(m, d);
}

int MocapIndex(const World& world, const std::string& body) {
  const mjModel* m = world.model();
  const int id = mj_name2id(m, mjOBJ_BODY, body.c_str());
  return id < 0 ? -1 : m->body_mocapid[id];
}

namespace {

int RequireMocap(const World& world, const std::string& body) {
  const int i = MocapIndex(world, body);
  if (i < 0) throw SimError("model has no mocap body named '" + body + "'");
  return i;
}

}  // namespace

void SetMocapPose(const World& world, SimState& state, const std::string& body,
                  const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_W) {
  const int i = RequireMocap(world, body);
  const Eigen::Quaterniond q = q_W.normalized();
  mjData* d = state.data();
  for (int k = 0; k < 3; ++k) d->mocap_pos[3 * i + k] = p_W[k];
  d->mocap_quat[4 * i + 0] = q.w();
  d->mocap_quat[4 * i + 1] = q.x();
  d->mocap_quat[4 * i + 2] = q.y();
  d->mocap_quat[4 * i + 3] = q.z();
}

Eigen::Isometry3d GetMocapPose(const World& world, const SimState& state, const std::string& body) {
  const int i = RequireMocap(world, body);
  const mjData* d = state.data();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(d->mocap_pos[3 * i], d->mocap_pos[3 * i + 1], d->mocap_pos[3 * i + 2]);
  X.linear() = Eigen::Quaterniond(d->mocap_quat[4 * i], d->mocap_quat[4 * i + 1], d->mocap_quat[4 * i + 2],
                                  d->mocap_quat[4 * i + 3]).normalized().toRotationMatrix();
  return X;
}

void ParkMocap(const World& world, SimState& state, const std::string& body) {
  RequireMocap(world, body);
  const mjModel* m = world.model();
  const int id = mj_name2id(m, mjOBJ_BODY, body.c_str());
  SetMocapPose(world, state, body, Eigen::Vector3d(m->body_pos[3 * id], m->body_pos[3 * id + 1], m->body_pos[3 * id + 2]),
               Eigen::Quaterniond(m->body_quat[4 * id], m->body_quat[4 * id + 1], m->body_quat[4 * id + 2],
                                  m->body_quat[4 * id + 3]));
}

io::JointState ReadJoints(const World& world, const SimState& state) {
  const mjData* d = state.data();
  io::JointState js;
  for (int j = 0; j < io::kArmDof; ++j) {
    js.position[j] = d->qpos[world.arm_qpos_adr()[j]];
    js.velocity[j] = d->qvel[world.arm_dof_adr()[j]];
  }
  const double travel = d->qpos[world.left_finger_qpos_adr()] + d->qpos[world.right_finger_qpos_adr()];
  js.gripper_width_m = std::clamp(kStroke - travel, 0.0, kStroke);
  return js;
}

}  // namespace irl::sim
