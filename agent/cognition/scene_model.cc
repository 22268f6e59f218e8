// IrlAgent's scene model (thesis 6.2.2-6.2.3): what it senses each tick (tags, fingertips,
// the person's hands), the proto-objects at the observation pose and the words it
// recognises them as, and which cameras it looks through next. Frames: B = robot base, m.
#include "agent/cognition/irl_agent.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "agent/cognition/object_frame.h"
#include "agent/cognition/perception_io.h"
#include "agent/geometry/kinematics.h"

namespace irl::agent::cognition {
using nlohmann::json;

void IrlAgent::Sense(const io::Observation& obs) {
  // Cameras may run slower than the control loop: without a new frame the last percepts stay.
  if (obs.wrist.valid()) {
    const Eigen::Isometry3d X_BC = geometry::ForwardKinematics(*model_, obs.joints.position, geometry::Frame::kWristCamera);
    // Attention: tags are looked for when the camera looks at the workspace (where people
    // show them), fingertips only while a demonstration is expected.
    percepts_ = Percepts{percepts_.tag_ids, {}, {}, percepts_.left_hand_B, percepts_.right_hand_B};
    percepts_.tag_ids.clear();
    if (AtObservation()) percepts_.tag_ids = DetectTagIds(obs.wrist, X_BC);
    const bool expect_fingers = ExpectsFingers();
    // The scene model is refreshed twice a second at the observation pose.
    const bool want_scene = AtObservation() && (!scene_fresh_ || obs.time_s - last_scene_s_ >= 0.5);
    FingertipPositions f;
    if (expect_fingers || want_scene) f = LocateFingertips(obs.wrist, X_BC);
    percepts_.thumb_B = f.thumb_B;
    percepts_.index_B = f.index_B;
    const bool props_in_view = !percepts_.tag_ids.empty() || f.thumb_B || f.index_B;
    if (want_scene && !props_in_view) {
      last_scene_s_ = obs.time_s;
      clean_frame_ = obs.wrist;
      clean_X_BC_ = X_BC;
      perception::ProtoObjectOptions po;
      po.table_z_B = config_.body.table_z_B;
      po.workspace_centre_B = config_.body.workspace_centre_B.head<2>();
      const std::vector<perception::ProtoObject> protos = DetectProtoObjects(obs.wrist, X_BC, po);
      std::vector<SceneObject> scene;
      for (const auto& p : protos) scene.push_back({p, "", 0.0});
      // Recognition: greedy by increasing distance, one proto-object per word.
      struct Match {
        double d;
        std::size_t i;
        std::string word;
      };
      std::vector<Match> matches;
      for (std::size_t i = 0; i < scene.size(); ++i) {
        for (const auto& [word, a] : perceptual_.appearances()) {
          const double d = knowledge::AppearanceDistance(AppearanceOf(scene[i].proto), a);
          if (d < knowledge::kRecognitionThreshold) matches.push_back({d, i, word});
        }
      }
      std::sort(matches.begin(), matches.end(), [](const Match& a, const Match& b) {
        return a.d != b.d ? a.d < b.d : (a.i != b.i ? a.i < b.i : a.word < b.word);
      });
      std::set<std::string> used;
      for (const Match& m : matches) {
        if (!scene[m.i].word.empty() || used.count(m.word)) continue;
        scene[m.i].word = m.word;
        scene[m.i].distance = m.d;
        used.insert(m.word);
      }
      scene_ = scene;
      if (!scene_fresh_) {
        json objs = json::array();
        for (const SceneObject& o : scene_) {
          objs.push_back({{"word", o.word}, {"x", std::round(o.proto.centroid_B.x() * 1000) / 1000},
                          {"y", std::round(o.proto.centroid_B.y() * 1000) / 1000}});
        }
        Trace({{"perception", "scene"}, {"objects", objs}});
      }
      scene_fresh_ = true;
      for (const SceneObject& o : scene_) {
        if (!o.word.empty()) working_.SetLocation(EntityFor(memory::EntityKind::kPhysicalObject, o.word), o.proto.centroid_B);
      }
    }
  }
  // The person's hands matter when the robot holds something to hand over.
  if (obs.scene.valid() && !held_object_.empty()) {
    const HandPositions h = LocateHands(obs.scene, config_.X_BS, config_.body.table_z_B);
    percepts_.left_hand_B = h.left_B;
    percepts_.right_hand_B = h.right_B;
  }
}

bool IrlAgent::ExpectsFingers() const {
  return pending_ && (pending_->type == ImpasseType::kUnknownObject || pending_->type == ImpasseType::kContradiction ||
                      pending_->type == ImpasseType::kMissingAffordance ||
                      pending_->type == ImpasseType::kUncertainPrediction);
}

// What Sense() will read on the next tick; it reads the state Tick() leaves. A wrist frame
// matters when tags or fingertips are looked for (AtObservation, ExpectsFingers) or when the
// last frame's tags or fingertips are still held (a new frame clears them); the scene frame
// only while something is held for a hand-over. A camera not asked for changes nothing.
io::Look IrlAgent::NextLook() const {
  io::Look look;
  look.wrist = AtObservation() || ExpectsFingers() || !percepts_.tag_ids.empty() || percepts_.thumb_B ||
               percepts_.index_B || (bin_clearer_ && bin_clearer_->WantsWrist());
  look.scene = !held_object_.empty();
  return look;
}

const SceneObject* IrlAgent::FindInScene(const std::string& word) const {
  for (const SceneObject& o : scene_) {
    if (o.word == word) return &o;
  }
  return nullptr;
}

}  // namespace irl::agent::cognition
