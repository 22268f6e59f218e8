#include "agent/irl/irl_agent.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "agent/bt/serialization.h"
#include "agent/irl/explainer.h"
#include "agent/irl/perception_io.h"
#include "agent/knowledge/goal.h"
#include "agent/learning/example_codec.h"
#include "agent/learning/trust_net.h"
#include "agent/memory/json_check.h"
#include "agent/motion/kinematics.h"
#include "sim/io/seed.h"

namespace irl::agent::irl {
using nlohmann::json;

namespace {

constexpr double kPointingRadiusM = 0.06;     // the pointed-at object is within this (xy) of the index tip
constexpr double kLiftBeforeMoveM = 0.15;     // TCP rise before carrying an object away
constexpr int kMaxAsksPerItem = 4;            // then the agent gives up the request
constexpr double kLookForHandS = 3.0;         // MoveTo(hand) fails if the hand is not seen in this time

std::string Fixed3(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.3f", v);
  return b;
}

Eigen::Vector2d ToObjectFrame(const perception::ProtoObject& o, const Eigen::Vector3d& p_B) {
  const Eigen::Vector2d d = p_B.head<2>() - o.centroid_B.head<2>();
  const double c = std::cos(o.heading_rad), s = std::sin(o.heading_rad);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

Eigen::Vector2d FromObjectFrame(const perception::ProtoObject& o, const Eigen::Vector2d& q_O) {
  const double c = std::cos(o.heading_rad), s = std::sin(o.heading_rad);
  return o.centroid_B.head<2>() + Eigen::Vector2d(c * q_O.x() - s * q_O.y(), s * q_O.x() + c * q_O.y());
}

knowledge::ObjectAppearance AppearanceOf(const perception::ProtoObject& o) {
  knowledge::ObjectAppearance a;
  a.mean_rgb = o.mean_rgb;
  a.height_m = o.height_m;
  a.length_m = o.extent_m.x();
  a.width_m = o.extent_m.y();
  return a;
}

std::string Capitalised(std::string s) {
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

}  // namespace

IrlAgent::IrlAgent(const IrlAgentConfig& config)
    : config_(config),
      model_(std::make_unique<RobotModel>(config.body.urdf_path)),
      parser_(language::Lexicon::Workshop(), config.parser),
      gate_(config.trust) {
  if (const std::string bad = ValidateTrustConfig(config_.trust); !bad.empty()) {
    throw std::invalid_argument("IrlAgentConfig::trust: " + bad);
  }
  q_observation_ = ObservationPose(*model_, config_.body);
  GraspExecutorOptions grasp;
  grasp.table_z_B = config_.body.table_z_B;
  grasp.ik.seed = io::StreamSeed(config_.body.seed, "agent.ik.grasp");
  MotorOptions motor;
  motor.ik.seed = io::StreamSeed(config_.body.seed, "agent.ik.motor");
  motor_ = std::make_unique<MotorController>(*model_, grasp, motor);
  registry_ = std::make_unique<bt::NodeRegistry>(MakeRegistry(*this));

  // Prior knowledge (table 6.2): the skills pickup and putin, locations, relations, people.
  procedural_.Add({"pickup", {"?obj"}, true, {}, PickupTemplate(), "prior"});
  procedural_.Add({"putin", {"?loc"}, true, {}, PutinTemplate(), "prior"});
  semantic_.AddConcept(memory::ConceptKind::kSkill, "pickup", {"pickup"}, "prior");
  semantic_.AddConcept(memory::ConceptKind::kSkill, "putin", {"putin"}, "prior");
  semantic_.AddConcept(memory::ConceptKind::kLocation, "hand", {"hand"}, "prior");
  semantic_.AddConcept(memory::ConceptKind::kLocation, "table", {"table"}, "prior");
  semantic_.AddConcept(memory::ConceptKind::kRelation, "In", {"in"}, "prior");
  semantic_.AddConcept(memory::ConceptKind::kRelation, "On", {"on"}, "prior");
  for (const knowledge::Human& h : config_.known_humans) semantic_.UpsertHuman(h, "prior");
  working_.AddEntity(memory::EntityKind::kSelf, "self");
  working_.AddEntity(memory::EntityKind::kLocation, "hand");
  working_.AddEntity(memory::EntityKind::kLocation, "gripper");
}

IrlAgent::~IrlAgent() {
  if (tree_) tree_->RemoveObserver(&recorder_);
}

// --- Output helpers ------------------------------------------------------------------------

void IrlAgent::Say(const std::string& text, const std::string& act, double now, io::AgentOutput& out,
                   const std::string& about) {
  io::Speech s;
  s.speaker = "robot";
  s.text = text;
  s.time_s = now;
  s.act = act;
  s.about = about;
  out.speech.push_back(s);
}

void IrlAgent::Trace(json entry) { trace_.push_back(entry.dump()); }

std::string IrlAgent::Learned(double now) const {
  return (current_tag_ >= 0 ? "human_" + std::to_string(current_tag_) : std::string("unknown")) + " at " +
         Fixed3(now) + " s";
}

int IrlAgent::EntityFor(memory::EntityKind kind, const std::string& name) {
  if (const memory::Entity* e = working_.FindEntity(name)) return e->id;
  return working_.AddEntity(kind, name);
}

const knowledge::Human* IrlAgent::CurrentHuman() const {
  return current_tag_ >= 0 ? semantic_.FindHuman(current_tag_) : nullptr;
}

std::string IrlAgent::CurrentHumanKey() const {
  return current_tag_ >= 0 ? "human_" + std::to_string(current_tag_) : "";
}

std::string IrlAgent::HandWord() const {
  const knowledge::Human* h = CurrentHuman();
  return h && !h->dominant_hand.empty() ? "your " + h->dominant_hand + " hand" : "your hand";
}

bool IrlAgent::AtObservation() const {
  return !motor_->Busy() && (last_motion_ == "to_observation" || last_motion_ == "retreat");
}

// --- Questions -----------------------------------------------------------------------------

void IrlAgent::Ask(ImpasseType type, const std::string& about, double now, io::AgentOutput& out) {
  std::string text;
  const std::string task_obj =
      request_ && !request_->args.empty() ? request_->task + " the " + request_->args[0] : about;
  switch (type) {
    case ImpasseType::kUnknownHuman:
      text = current_tag_ < 0 ? "Hello! Please show me your tag."
                              : "Hello! I do not know you yet. Please type your name and your dominant hand.";
      break;
    case ImpasseType::kUnknownGoal:
      text = "I do not know how to " + about + ". What is the goal of " + about + "?";
      break;
    case ImpasseType::kUnknownObject:
      text = "I do not know what a " + about + " is. Please point at the " + about + ".";
      break;
    case ImpasseType::kUnknownProcedureStep: {
      const memory::SkillRecord* s = procedural_.Find(about);
      text = s && !s->steps.empty() ? "What should I do next to " + task_obj + "?"
                                    : "What is the first step to " + task_obj + "?";
      break;
    }
    case ImpasseType::kMissingAffordance:
      text = "Please show me where to take the " + about + ", and where not to.";
      break;
    case ImpasseType::kUnclearSpeech:
      text = "Sorry, I did not understand. Can you repeat?";
      break;
    case ImpasseType::kUncertainPrediction:
      text = "I am not sure where to take the " + about + ". Please show me.";
      break;
  }
  io::Speech s;
  s.speaker = "robot";
  s.text = text;
  s.time_s = now;
  s.act = "ask";
  s.question = ImpasseName(type);
  s.about = about;
  out.speech.push_back(s);
  if (type != ImpasseType::kUnclearSpeech) {
    Pending p;
    p.type = type;
    p.about = about;
    p.asked_s = now;
    pending_ = p;
  }
  Trace({{"question", ImpasseName(type)}, {"about", about}});
}

// --- Perception ----------------------------------------------------------------------------

void IrlAgent::Sense(const io::Observation& obs) {
  // Cameras may run slower than the control loop: without a new frame the last percepts stay.
  if (obs.wrist.valid()) {
    const Eigen::Isometry3d X_BC = ForwardKinematics(*model_, obs.joints.position, Frame::kWristCamera);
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
  return pending_ && (pending_->type == ImpasseType::kUnknownObject ||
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
               percepts_.index_B;
  look.scene = !held_object_.empty();
  return look;
}

const SceneObject* IrlAgent::FindInScene(const std::string& word) const {
  for (const SceneObject& o : scene_) {
    if (o.word == word) return &o;
  }
  return nullptr;
}

std::optional<io::Grasp> IrlAgent::GraspFor(const std::string& human_key, const std::string& object) const {
  const memory::AffordanceModel* m = perceptual_.Affordance(human_key, object);
  const SceneObject* o = FindInScene(object);
  if (!m || !o) return std::nullopt;
  if (m->method == "cnn") {
    learning::ShapeOptions so;
    so.table_z_B = config_.body.table_z_B;
    const learning::ShapeImage shape = learning::ShapeFromDepth(clean_frame_, clean_X_BC_, so, o->proto.centroid_px);
    const learning::GraspPixel px = learning::GraspFromMap(shape, Network(human_key, object).Predict(shape));
    if (!px.valid) return std::nullopt;
    learning::GraspHeightOptions ho;
    ho.table_z_B = config_.body.table_z_B;
    io::Grasp g = learning::ToBaseGrasp(px, clean_frame_, clean_X_BC_, ho);
    // The network says where; how the fingers pinched says how: the jaws close along the
    // demonstrated thumb -> index line (in the object frame), which the PCA of the map
    // cannot tell on a round part such as the wrench's head.
    Eigen::Vector2d dir(0, 0);
    for (const memory::AffordanceDemo& d : m->demos) {
      if (d.authorised) dir += Eigen::Vector2d(std::cos(2.0 * d.closing_O), std::sin(2.0 * d.closing_O));
    }
    if (dir.norm() > 1e-9) g.theta = o->proto.heading_rad + 0.5 * std::atan2(dir.y(), dir.x());
    return g;
  }
  // Stand-in affordance (perceptual_memory.h): the mean authorised point and closing
  // direction, in the object frame, re-applied to the object as it lies now.
  Eigen::Vector2d mid(0, 0), dir(0, 0);
  double height = 0.0;
  int n = 0;
  for (const memory::AffordanceDemo& d : m->demos) {
    if (!d.authorised) continue;
    mid += d.midpoint_O;
    height += d.height_m;
    const double a = 2.0 * d.closing_O;  // axial mean: theta and theta + pi grip alike
    dir += Eigen::Vector2d(std::cos(a), std::sin(a));
    ++n;
  }
  if (n == 0) return std::nullopt;
  mid /= n;
  height /= n;
  const Eigen::Vector2d p = FromObjectFrame(o->proto, mid);
  io::Grasp g;
  g.x = p.x();
  g.y = p.y();
  g.z = config_.body.table_z_B + height;
  g.theta = o->proto.heading_rad + 0.5 * std::atan2(dir.y(), dir.x());
  return g;
}

const learning::AffordanceModel& IrlAgent::Network(const std::string& human_key, const std::string& object) const {
  auto it = networks_.find({human_key, object});
  if (it == networks_.end()) {
    const memory::AffordanceModel* m = perceptual_.Affordance(human_key, object);
    if (!m || m->method != "cnn") throw std::logic_error("IrlAgent::Network: no network for " + human_key + ", " + object);
    it = networks_.emplace(std::make_pair(human_key, object), learning::AffordanceModel::Load(m->weights)).first;
  }
  return it->second;
}

const learning::TrustEstimator& IrlAgent::Estimator(const std::string& human_key, const std::string& object) const {
  auto it = estimators_.find({human_key, object});
  if (it == estimators_.end()) {
    const memory::AffordanceModel* m = perceptual_.Affordance(human_key, object);
    std::unique_ptr<learning::TrustEstimator> e;
    const std::string& method = config_.trust.method;
    const std::size_t nets = m ? m->trust_nets.size() : 0;
    if (method == "trustnet" && nets >= 1) {
      e = learning::MakeTrustNetEstimator(learning::TrustNet::Load(m->trust_nets[0]));
    } else if (method == "trustnet_weighted_ensemble" && nets >= 2) {
      e = learning::MakeWeightedTrustNetEnsemble(learning::TrustNet::Load(m->trust_nets[0]),
                                                 learning::TrustNet::Load(m->trust_nets[1]));
    } else {
      // map_value, or a model taught before the trust networks existed (a loaded state): the
      // map's own value at the chosen pixel, the baseline that needs no extra network.
      e = learning::MakeMapValueEstimator();
    }
    it = estimators_.emplace(std::make_pair(human_key, object), std::move(e)).first;
  }
  return *it->second;
}

learning::TrainingExample IrlAgent::DemonstrationExample(const std::vector<memory::AffordanceDemo>& demos,
                                                         const SceneObject& o) const {
  // Thesis 4.3.2: the object's binary shape from a frame without the fingers in it, the label
  // map from the demonstrated fingertip positions.
  learning::ShapeOptions so;
  so.table_z_B = config_.body.table_z_B;
  learning::TrainingExample ex;
  ex.shape = learning::ShapeFromDepth(clean_frame_, clean_X_BC_, so, o.proto.centroid_px);
  std::vector<learning::FingertipGesture> gestures;
  for (const memory::AffordanceDemo& d : demos) {
    gestures.push_back(learning::GestureFromBase(d.thumb_B, d.index_B, d.authorised, clean_frame_.intrinsics, clean_X_BC_));
  }
  ex.labels = learning::MakeLabelMap(ex.shape, gestures);
  return ex;
}

std::vector<std::string> IrlAgent::Recalibrate(const std::string& human_key, const std::string& object,
                                               const learning::AffordanceModel& net, const memory::AffordanceModel& m,
                                               json* report) const {
  const TrustConfig& tc = config_.trust;
  if (tc.method != "trustnet" && tc.method != "trustnet_weighted_ensemble") return {};
  // The calibration set comes only from what the agent knows (thesis 7.2, issue 5): held-out
  // augmented views of its demonstrations, labelled by where the network's grasp falls on the
  // demonstrated label map, plus the grasps it executed and sensed failing.
  std::vector<learning::TrainingExample> examples;
  for (const std::string& b : m.examples) examples.push_back(learning::DecodeExample(b));
  const std::string key = human_key + "." + object + "." + std::to_string(m.examples.size());
  std::vector<learning::TrustSample> cal = learning::CalibrationSet(
      net, examples, tc.calibration_views, io::StreamSeed(config_.body.seed, "agent.trust.calibration." + key));
  for (const std::string& b : m.failed_grasps) {
    learning::AppendExecutedOutcome(cal, net, learning::DecodeExample(b).shape, true, tc.failed_grasp_weight);
  }
  int failures = 0;
  for (const learning::TrustSample& t : cal) failures += t.wrong ? 1 : 0;
  std::vector<std::string> nets;
  json trained = json::array();
  const std::vector<double> gammas = tc.method == "trustnet" ? std::vector<double>{1.0} : std::vector<double>{1.0, 100.0};
  for (double gamma : gammas) {
    learning::TrustNetOptions to;
    to.gamma = gamma;
    to.epochs = tc.trustnet_epochs;
    to.seed = io::StreamSeed(config_.body.seed, "agent.trust.net." + key + "." + std::to_string(static_cast<int>(gamma)));
    learning::TrustNetReport tr;
    nets.push_back(learning::TrustNet::Train(cal, to, &tr).Save());
    trained.push_back({{"gamma", gamma}, {"steps", tr.steps}, {"first_epoch_loss", tr.first_epoch_loss},
                       {"last_epoch_loss", tr.last_epoch_loss}});
  }
  *report = {{"calibration_views", tc.calibration_views}, {"failed_grasps", m.failed_grasps.size()},
             {"samples", cal.size()}, {"wrong", failures}, {"trust_nets", trained}};
  return nets;
}

memory::AffordanceModel IrlAgent::LearnGrasp(const std::string& human_key, const std::string& object,
                                             const std::vector<memory::AffordanceDemo>& demos, const SceneObject& o,
                                             bool refine, double now, json* report) const {
  const memory::AffordanceModel* old = perceptual_.Affordance(human_key, object);
  refine = refine && old && old->method == "cnn" && config_.affordance_method == "cnn";
  memory::AffordanceModel m;
  if (refine) m = *old;
  m.demos.insert(m.demos.end(), demos.begin(), demos.end());
  m.learned_from = Learned(now);
  *report = nullptr;
  if (config_.affordance_method != "cnn") {
    m.method = "demonstrated_point";
    m.demos = demos;
    return m;
  }
  m.method = "cnn";
  const learning::TrainingExample ex = DemonstrationExample(demos, o);
  std::vector<learning::TrainingExample> examples;
  for (const std::string& b : m.examples) examples.push_back(learning::DecodeExample(b));
  examples.push_back(ex);
  if (config_.trust.Enabled()) m.examples.push_back(learning::EncodeExample(ex));
  learning::TrainOptions to;
  to.tuples = config_.train_tuples;
  to.encoder_file = config_.encoder_file;
  to.seed = io::StreamSeed(config_.body.seed, "agent.affordance." + human_key + "." + object +
                                                  (refine ? "." + std::to_string(examples.size()) : std::string()));
  learning::AffordanceModel current;
  if (refine) {
    // Thesis 7.3.1: a few epochs from the current weights, on every example so far.
    current = Network(human_key, object);
    to.init_from = &current;
    to.tuples = config_.trust.retrain_tuples;
    to.epochs = config_.trust.retrain_epochs;
  }
  learning::TrainReport tr;
  const learning::AffordanceModel net = learning::AffordanceModel::Train(examples, to, &tr);
  m.weights = net.Save();
  // Deterministic figures only (the wall time goes to no result).
  *report = {{"tuples", to.tuples}, {"epochs", to.epochs}, {"from_current_weights", refine},
             {"examples", examples.size()}, {"steps", tr.steps}, {"first_epoch_loss", tr.first_epoch_loss},
             {"last_epoch_loss", tr.last_epoch_loss}, {"authorised_pixels", ex.labels.Count(1)},
             {"prohibited_pixels", ex.labels.Count(-1)}, {"object_pixels", ex.shape.ObjectPixels()}};
  if (config_.trust.Enabled()) {
    json cal = nullptr;
    m.trust_nets = Recalibrate(human_key, object, net, m, &cal);
    if (!cal.is_null()) (*report)["calibration"] = cal;
  }
  return m;
}

// --- Identification and dialogue ------------------------------------------------------------

void IrlAgent::Identify(const io::Observation& obs, io::AgentOutput& out) {
  for (int id : percepts_.tag_ids) {
    if (id == current_tag_) continue;
    current_tag_ = id;
    Trace({{"identified", "human_" + std::to_string(id)}});
    const knowledge::Human* h = semantic_.FindHuman(id);
    if (h && h->Characterised()) {
      Say("Hello " + h->name + ".", "greet", obs.time_s, out, h->Key());
    } else if (!pending_ || pending_->type != ImpasseType::kUnknownHuman) {
      Ask(ImpasseType::kUnknownHuman, "human_" + std::to_string(id), obs.time_s, out);
    }
    break;
  }
}

void IrlAgent::Listen(const io::Heard& heard, double now, io::AgentOutput& out) {
  for (const io::KeyboardEntry& k : heard.keyboard) {
    if (!pending_ || pending_->type != ImpasseType::kUnknownHuman || current_tag_ < 0) continue;
    if (k.field == "name") pending_->name = k.value;
    if (k.field == "dominant_hand" && (k.value == "left" || k.value == "right")) pending_->dominant_hand = k.value;
    if (!pending_->name.empty() && !pending_->dominant_hand.empty()) {
      knowledge::Human h;
      h.tag_id = current_tag_;
      h.name = pending_->name;
      h.dominant_hand = pending_->dominant_hand;
      semantic_.UpsertHuman(h, Learned(now));
      learned_.push_back({{"kind", "human"}, {"human", h.Key()}, {"name", h.name},
                          {"dominant_hand", h.dominant_hand}, {"time_s", now}});
      Trace({{"memory", "semantic"}, {"write", "human " + h.Key() + " = " + h.name + ", " + h.dominant_hand + "-handed"}});
      pending_.reset();
      Say("Nice to meet you, " + h.name + ".", "greet", now, out, h.Key());
    }
  }
  for (const io::Speech& s : heard.speech) {
    const language::ParsedUtterance u = parser_.Parse(s);
    Trace({{"heard", s.text}, {"intent", language::IntentName(u.intent)}});
    if (u.intent == language::Intent::kRepeat) {
      Ask(ImpasseType::kUnclearSpeech, u.repeat_reason, now, out);
      continue;
    }
    if (u.intent == language::Intent::kWhy || u.intent == language::Intent::kWhat ||
        u.intent == language::Intent::kHow) {
      Say(Explain(u.intent), "explain", now, out, language::IntentName(u.intent));
      continue;
    }
    if (pending_) {
      HandleAnswer(u, now, out);
      continue;
    }
    if (u.intent == language::Intent::kCommand && !u.verb.empty()) {
      Request r;
      r.task = u.verb;
      r.args = u.objects;
      if (r.args.empty() && !u.location.empty()) r.args.push_back(u.location);
      r.human_key = CurrentHumanKey();
      queue_.push_back(r);
      last_request_text_ = u.text;
      Trace({{"request", ToString(r)}});
    } else {
      Ask(ImpasseType::kUnclearSpeech, "not a request", now, out);
    }
  }
}

void IrlAgent::HandleAnswer(const language::ParsedUtterance& u, double now, io::AgentOutput& out) {
  Pending& p = *pending_;
  const auto reask = [&]() {
    const ImpasseType t = p.type;
    const std::string about = p.about;
    Ask(t, about, now, out);
  };
  switch (p.type) {
    case ImpasseType::kUnknownHuman:
      reask();  // answered at the keyboard, not by speech
      return;
    case ImpasseType::kUnknownGoal: {
      if (u.intent != language::Intent::kGoalStatement || u.objects.empty() || u.location.empty()) return reask();
      const std::string rel = u.relation == "on" ? "On" : "In";
      knowledge::Goal g{{{rel, {u.objects[0], u.location}}}};
      std::map<std::string, std::string> bind;
      if (request_ && !request_->args.empty()) bind["?obj"] = request_->args[0];
      const knowledge::Goal general = knowledge::Generalise(g, bind);
      semantic_.SetTaskGoal(p.about, general);
      const int task = semantic_.AddConcept(memory::ConceptKind::kTask, p.about, {p.about}, Learned(now));
      const int loc = semantic_.AddConcept(memory::ConceptKind::kLocation, u.location, {u.location}, "prior");
      semantic_.Relate(task, "goal_of", loc);
      if (!procedural_.Find(p.about)) procedural_.Add({p.about, {"?obj"}, false, {}, nullptr, Learned(now)});
      learned_.push_back({{"kind", "goal"}, {"task", p.about}, {"goal", knowledge::ToString(general)}, {"time_s", now}});
      Trace({{"memory", "semantic"}, {"write", "goal of " + p.about + " = " + knowledge::ToString(general)}});
      Say("I see: the goal of " + p.about + " is " + knowledge::ToString(knowledge::Bind(general, bind)) + ".",
          "say", now, out);
      pending_.reset();
      RebuildTree();
      return;
    }
    case ImpasseType::kUnknownProcedureStep: {
      if (u.intent != language::Intent::kCommand || u.verb.empty() || !procedural_.Find(u.verb) || u.verb == p.about) {
        return reask();
      }
      knowledge::SkillStep step{u.verb, u.objects};
      if (step.args.empty() && !u.location.empty()) step.args.push_back(u.location);
      if (request_) {
        for (auto& a : step.args) {
          if (!request_->args.empty() && a == request_->args[0]) a = "?obj";
        }
      }
      memory::SkillRecord* task = procedural_.FindMutable(p.about);
      if (!task) return reask();
      task->steps.push_back(step);
      learned_.push_back({{"kind", "procedure_step"}, {"task", p.about}, {"step", knowledge::ToString(step)},
                          {"index", task->steps.size() - 1}, {"time_s", now}});
      Trace({{"memory", "procedural"}, {"write", p.about + " += " + knowledge::ToString(step)}});
      Say("OK, " + u.text + ".", "say", now, out);
      pending_.reset();
      RebuildTree();
      return;
    }
    case ImpasseType::kUnknownObject: {
      const bool names_it = std::find(u.objects.begin(), u.objects.end(), p.about) != u.objects.end();
      if (!names_it) return reask();
      const SceneObject* best = nullptr;
      double best_d = kPointingRadiusM;
      if (percepts_.index_B) {
        for (const SceneObject& o : scene_) {
          const double d = (o.proto.centroid_B.head<2>() - percepts_.index_B->head<2>()).norm();
          if (d < best_d) {
            best_d = d;
            best = &o;
          }
        }
      }
      if (!best) {
        Say("I cannot see where you are pointing.", "say", now, out);
        return reask();
      }
      const knowledge::ObjectAppearance a = AppearanceOf(best->proto);
      perceptual_.LearnAppearance(p.about, a);
      semantic_.AddConcept(memory::ConceptKind::kObject, p.about, {p.about}, Learned(now));
      const int e = EntityFor(memory::EntityKind::kPhysicalObject, p.about);
      working_.SetLocation(e, best->proto.centroid_B);
      learned_.push_back({{"kind", "object"}, {"object", p.about},
                          {"appearance", {{"mean_rgb", {a.mean_rgb[0], a.mean_rgb[1], a.mean_rgb[2]}},
                                          {"height_m", a.height_m}, {"length_m", a.length_m}, {"width_m", a.width_m}}},
                          {"time_s", now}});
      Trace({{"memory", "perceptual"}, {"write", "appearance of " + p.about}});
      scene_fresh_ = false;  // recognise again with the new model
      for (SceneObject& o : scene_) {
        if (&o == best) o.word = p.about;
      }
      Say("Thank you, I will remember the " + p.about + ".", "say", now, out);
      pending_.reset();
      RebuildTree();
      return;
    }
    case ImpasseType::kMissingAffordance:
    case ImpasseType::kUncertainPrediction: {
      const SceneObject* o = FindInScene(p.about);
      if (u.intent == language::Intent::kYes) {
        bool any = false;
        for (const auto& d : p.demos) any = any || d.authorised;
        if (!any || !o) return reask();
        const std::string human = CurrentHumanKey();
        json train_report = nullptr;
        const bool refine = p.type == ImpasseType::kUncertainPrediction;
        const memory::AffordanceModel m = LearnGrasp(human, p.about, p.demos, *o, refine, now, &train_report);
        networks_.erase({human, p.about});
        estimators_.erase({human, p.about});
        if (m.method == "cnn") {
          Trace({{"learning", refine ? "affordance network, refined" : "affordance network"}, {"human", human},
                 {"object", p.about}, {"report", train_report}});
        }
        perceptual_.SetAffordance(human, p.about, m);
        shown_this_request_.insert(p.about);  // the next grasp of it in this request follows the lesson
        if (!p.part_word.empty()) part_words_[{human, p.about}] = p.part_word;
        memory::SkillRecord* pickup = procedural_.FindMutable("pickup");
        const bool added = AddHumanBranch(&pickup->tree, human);
        learned_.push_back({{"kind", "affordance"}, {"human", human}, {"object", p.about},
                            {"method", m.method}, {"part_word", p.part_word}, {"asked", ImpasseName(p.type)},
                            {"demonstrations", p.demos.size()}, {"training", train_report}, {"time_s", now}});
        Trace({{"memory", "perceptual"}, {"write", "affordance (" + human + ", " + p.about + ")"}});
        if (added) Trace({{"memory", "procedural"}, {"write", "pickup: branch " + human}});
        Say("Thank you, I will take the " + p.about + " like this.", "say", now, out);
        pending_.reset();
        RebuildTree();
        return;
      }
      const bool authorised = u.intent == language::Intent::kCommand;
      const bool prohibited = u.intent == language::Intent::kNo;
      if (!authorised && !prohibited) return reask();
      if (!o || !percepts_.thumb_B || !percepts_.index_B) {
        Say("I cannot see your fingers on the " + p.about + ". Please show me again.", "say", now, out, "retry");
        return;
      }
      memory::AffordanceDemo d;
      d.authorised = authorised;
      d.thumb_B = *percepts_.thumb_B;
      d.index_B = *percepts_.index_B;
      d.midpoint_O = ToObjectFrame(o->proto, 0.5 * (d.thumb_B + d.index_B));
      d.height_m = 0.5 * (d.thumb_B.z() + d.index_B.z()) - config_.body.table_z_B;
      const Eigen::Vector3d dir = d.index_B - d.thumb_B;
      d.closing_O = std::atan2(dir.y(), dir.x()) - o->proto.heading_rad;
      d.time_s = now;
      p.demos.push_back(d);
      if (authorised && !u.part.empty()) p.part_word = u.part;
      Trace({{"demonstration", authorised ? "authorised" : "prohibited"}, {"object", p.about},
             {"midpoint_O", {d.midpoint_O.x(), d.midpoint_O.y()}}});
      Say(authorised ? "I see, here." : "I see, not there.", "say", now, out);
      return;
    }
    case ImpasseType::kUnclearSpeech:
      return;
  }
}

// --- Requests and the behaviour tree --------------------------------------------------------

void IrlAgent::RebuildTree() {
  if (!request_) return;
  if (tree_) {
    tree_->Halt();
    tree_->RemoveObserver(&recorder_);
  }
  const json j = RequestTree(*request_, procedural_, semantic_);
  tree_ = std::make_unique<bt::Tree>(bt::TreeFromJson(j, *registry_));
  tree_->AddObserver(&recorder_);
  recorder_.Clear();
  recorder_seen_ = 0;
}

void IrlAgent::StartRequest(const Request& r, double now, io::AgentOutput& out) {
  request_ = r;
  if (request_->human_key.empty()) request_->human_key = CurrentHumanKey();
  delivered_to_.clear();
  asks_.clear();
  shown_this_request_.clear();
  decision_.reset();
  RebuildTree();
  Trace({{"request_started", ToString(*request_)}});
}

void IrlAgent::FinishRequest(bool achieved, const std::string& text, double now, io::AgentOutput& out) {
  const std::string about = request_ ? ToString(*request_) : "";
  Say(text, "done", now, out, about);
  Trace({{"request_finished", about}, {"achieved", achieved}});
  if (tree_) {
    tree_->Halt();
    tree_->RemoveObserver(&recorder_);
  }
  tree_.reset();
  // The person took the object away: the robot no longer knows where it is.
  for (const auto& p : working_.Query("In")) {
    const memory::Entity* loc = working_.Get(p.args.size() > 1 ? p.args[1] : -1);
    if (loc && loc->name == "hand") working_.Retract("In", p.args);
  }
  request_.reset();
}

std::optional<Impasse> IrlAgent::FindImpasse() const {
  // The last leaf that turned to failure during this tick made the root fail (in a
  // sequence the failing child, in a fallback the last one tried).
  const auto& changes = recorder_.changes();
  for (std::size_t i = changes.size(); i-- > recorder_seen_;) {
    const bt::StatusChange& c = changes[i];
    if (c.current != bt::Status::kFailure) continue;
    if (c.kind != bt::NodeKind::kCondition && c.kind != bt::NodeKind::kAction) continue;
    const bt::Node* n = tree_ ? tree_->Find(c.path) : nullptr;
    if (!n) return std::nullopt;
    const json params = n->parameters();
    if (!params.contains("impasse")) return std::nullopt;
    const auto type = ImpasseFromName(params["impasse"].get<std::string>());
    if (!type) return std::nullopt;
    Impasse imp;
    imp.type = *type;
    imp.node_path = c.path;
    if (params.contains("object")) imp.about = params["object"];
    else if (params.contains("task")) imp.about = params["task"];
    else if (params.contains("human")) imp.about = params["human"];
    else imp.about = CurrentHumanKey();
    return imp;
  }
  return std::nullopt;
}

void IrlAgent::Act(const io::Observation& obs, io::AgentOutput& out) {
  const double now = obs.time_s;
  if (pending_ && now - pending_->asked_s > config_.answer_timeout_s) {
    const Pending p = *pending_;
    Ask(p.type, p.about, now, out);  // nobody answered: ask again
  }
  if (!request_ && !pending_ && !queue_.empty()) {
    const Request r = queue_.front();
    queue_.pop_front();
    StartRequest(r, now, out);
  }
  if (!request_ || pending_ || !tree_) return;
  const bt::Status st = tree_->Tick(now);
  for (std::size_t i = recorder_seen_; i < recorder_.changes().size(); ++i) {
    Trace({{"bt", bt::ToJson(recorder_.changes()[i])}});
  }
  if (st == bt::Status::kRunning) {
    recorder_seen_ = recorder_.changes().size();
    return;
  }
  if (st == bt::Status::kSuccess) {
    recorder_seen_ = recorder_.changes().size();
    const std::string obj = request_->args.empty() ? "" : request_->args[0];
    const std::string text = request_->task == "pickup" ? "I have the " + obj + "."
                             : delivered_to_ == "hand" && !obj.empty() ? "Here is the " + obj + "."
                                                                       : "Done.";
    FinishRequest(true, text, now, out);
    return;
  }
  const std::optional<Impasse> imp = FindImpasse();
  recorder_seen_ = recorder_.changes().size();
  if (!imp) {
    std::string why = motor_->failed() ? motor_->failure() : "";
    FinishRequest(false, "I could not " + ToString(*request_) + (why.empty() ? "." : ": " + why + "."), now, out);
    return;
  }
  const std::string key = std::string(ImpasseName(imp->type)) + ":" + imp->about;
  if (++asks_[key] > kMaxAsksPerItem) {
    FinishRequest(false, "I give up " + ToString(*request_) + ".", now, out);
    return;
  }
  Trace({{"impasse", ImpasseName(imp->type)}, {"about", imp->about}, {"node", imp->node_path}});
  Ask(imp->type, imp->about, now, out);
}

// --- SkillContext ----------------------------------------------------------------------------

bool IrlAgent::CheckCondition(const std::string& type, const json& params, double now_s) {
  const auto str = [&](const char* k) { return params.contains(k) ? params[k].get<std::string>() : std::string(); };
  if (type == "KnowsHuman") {
    const knowledge::Human* h = CurrentHuman();
    return h && h->Characterised();
  }
  if (type == "KnowsGoal") return semantic_.TaskGoal(str("task")).has_value();
  if (type == "KnowsObject") return perceptual_.Appearance(str("object")) != nullptr;
  if (type == "GoalHolds") {
    const auto g = knowledge::ParseGoal(str("goal"));
    if (!g) return false;
    for (const auto& p : g->conjunction) {
      std::vector<int> args;
      for (const auto& a : p.args) {
        const memory::Entity* e = working_.FindEntity(a);
        if (!e) return false;
        args.push_back(e->id);
      }
      if (!working_.Holds(p.name, args)) return false;
    }
    return true;
  }
  if (type == "IsHolding") return !held_object_.empty() && held_object_ == str("object");
  if (type == "IsHoldingSomething") return !held_object_.empty();
  if (type == "SeesObject") return FindInScene(str("object")) != nullptr;
  if (type == "IsHuman") return CurrentHumanKey() == str("human");
  if (type == "HasAffordance") return perceptual_.Affordance(str("human"), str("object")) != nullptr;
  if (type == "Delivered") return !delivered_to_.empty() && delivered_to_ == str("location");
  throw std::logic_error("unknown condition type " + type);
}

bt::Status IrlAgent::RunAction(const std::string& type, const json& params, double now, bool first) {
  const auto str = [&](const char* k) { return params.contains(k) ? params[k].get<std::string>() : std::string(); };
  const io::Observation& obs = last_obs_;
  if (type == "TrustsGrasp") return TrustsGrasp(str("human"), str("object"), first);
  if (type == "Grasp") {
    const std::string object = str("object");
    if (first) {
      action_stage_ = 0;
      if (!AtObservation()) {
        motor_->MoveJoints(q_observation_, obs, "to_observation");
        last_motion_ = "to_observation";
        scene_fresh_ = false;
      }
    }
    if (action_stage_ == 0) {
      if (!AtObservation() || !scene_fresh_) return bt::Status::kRunning;
      const std::optional<io::Grasp> g = GraspFor(str("human"), object);
      if (!g) return bt::Status::kFailure;
      episodic_.RecordBeforeAction(working_, "pickup(" + object + ")", now);
      motor_->Grasp(*g, obs);
      last_motion_ = "grasp";
      scene_fresh_ = false;
      action_stage_ = 1;
      last_grasp_human_ = str("human");
      const auto it = part_words_.find({last_grasp_human_, object});
      last_grasp_part_ = it == part_words_.end() ? "" : it->second;
      Trace({{"action", "grasp"}, {"object", object}, {"human", last_grasp_human_},
             {"grasp_B", {g->x, g->y, g->z, g->theta}}});
      return bt::Status::kRunning;
    }
    if (motor_->Busy()) return bt::Status::kRunning;
    const auto& report = motor_->grasp_report();
    if (report) grasp_reports_.push_back(*report);
    if (report && !report->sensed_success && decision_ && decision_->object == object &&
        decision_->human == str("human")) {
      // A sensed failure joins the calibration set of the next recalibration (issue 5).
      if (const memory::AffordanceModel* m = perceptual_.Affordance(decision_->human, object); m && m->method == "cnn") {
        memory::AffordanceModel updated = *m;
        learning::TrainingExample e;
        e.shape = decision_->shape;
        updated.failed_grasps.push_back(learning::EncodeExample(e));
        perceptual_.SetAffordance(decision_->human, object, updated);
        Trace({{"memory", "perceptual"}, {"write", "failed grasp of " + object + " kept for calibration"}});
      }
    }
    if (!report || !report->sensed_success) return bt::Status::kFailure;
    held_object_ = object;
    delivered_to_.clear();
    const int e = EntityFor(memory::EntityKind::kPhysicalObject, object);
    working_.Assert("In", {e, EntityFor(memory::EntityKind::kLocation, "gripper")}, now);
    Trace({{"memory", "working"}, {"write", "In(" + object + ", gripper)"}});
    return bt::Status::kSuccess;
  }
  if (type == "MoveTo") {
    const std::string loc = str("location");
    if (first) {
      action_stage_ = -1;  // waiting to see the hand
      move_started_s_ = now;
    }
    if (action_stage_ == -1) {
      const knowledge::Human* h = CurrentHuman();
      std::optional<Eigen::Vector3d> hand;
      if (loc == "hand" && h) hand = h->dominant_hand == "left" ? percepts_.left_hand_B : percepts_.right_hand_B;
      if (!hand) {
        // The scene camera may not have a fresh frame yet: look for the hand for a while.
        return now - move_started_s_ < kLookForHandS ? bt::Status::kRunning : bt::Status::kFailure;
      }
      action_stage_ = 0;
      target_B_ = *hand + Eigen::Vector3d(0, 0, io::kHandoverAboveHandM);
      Eigen::Isometry3d up = motor_->CommandedTcp();
      up.translation().z() += kLiftBeforeMoveM;
      episodic_.RecordBeforeAction(working_, "putin(" + loc + ")", now);
      if (!motor_->MoveTcp(up, obs, "lift")) return bt::Status::kFailure;
      last_motion_ = "lift";
      Trace({{"action", "move_to"}, {"location", loc},
             {"target_B", {target_B_.x(), target_B_.y(), target_B_.z()}}});
      return bt::Status::kRunning;
    }
    if (motor_->Busy()) return bt::Status::kRunning;
    if (action_stage_ == 0) {
      Eigen::Isometry3d X = motor_->CommandedTcp();
      X.translation() = target_B_;
      // Keep the tool top-down; try turning about z_B if the first orientation is out of reach.
      bool ok = false;
      for (int k = 0; k < 12 && !ok; ++k) {
        Eigen::Isometry3d Xk = X;
        Xk.linear() = Eigen::AngleAxisd(k * M_PI / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix() * X.linear();
        ok = motor_->MoveTcp(Xk, obs, "to_hand");
      }
      if (!ok) return bt::Status::kFailure;
      last_motion_ = "to_hand";
      action_stage_ = 1;
      return bt::Status::kRunning;
    }
    return bt::Status::kSuccess;
  }
  if (type == "OpenGripper") {
    if (first) {
      motor_->Gripper(0.0, obs);
      return bt::Status::kRunning;
    }
    if (motor_->Busy()) return bt::Status::kRunning;
    const std::string obj = held_object_;
    if (!obj.empty()) {
      const int e = EntityFor(memory::EntityKind::kPhysicalObject, obj);
      working_.Retract("In", {e, EntityFor(memory::EntityKind::kLocation, "gripper")});
      working_.Assert("In", {e, EntityFor(memory::EntityKind::kLocation, "hand")}, now);
      Trace({{"memory", "working"}, {"write", "In(" + obj + ", hand)"}});
    }
    held_object_.clear();
    delivered_to_ = "hand";
    return bt::Status::kSuccess;
  }
  if (type == "Retreat") {
    if (first) {
      motor_->MoveJoints(q_observation_, obs, "retreat");
      last_motion_ = "retreat";
      scene_fresh_ = false;
      return bt::Status::kRunning;
    }
    return motor_->Busy() ? bt::Status::kRunning : bt::Status::kSuccess;
  }
  throw std::logic_error("unknown action type " + type);
}

void IrlAgent::HaltAction(const std::string& type, double now_s) {}

bt::Status IrlAgent::TrustsGrasp(const std::string& human, const std::string& object, bool first) {
  if (!config_.trust.Enabled()) return bt::Status::kSuccess;
  const memory::AffordanceModel* m = perceptual_.Affordance(human, object);
  // Nothing to score (the stand-in), or the person has just shown it during this request.
  if (!m || m->method != "cnn" || shown_this_request_.count(object)) return bt::Status::kSuccess;
  if (first && !AtObservation()) {
    motor_->MoveJoints(q_observation_, last_obs_, "to_observation");
    last_motion_ = "to_observation";
    scene_fresh_ = false;
  }
  if (!AtObservation() || !scene_fresh_) return bt::Status::kRunning;
  // The same decision on the same view: a person's branch failed on it and the default branch
  // asks it again (skill_library.h).
  if (decision_ && decision_->human == human && decision_->object == object && decision_->scene_s == last_scene_s_) {
    return decision_->ask ? bt::Status::kFailure : bt::Status::kSuccess;
  }
  const SceneObject* o = FindInScene(object);
  if (!o) return bt::Status::kFailure;
  learning::ShapeOptions so;
  so.table_z_B = config_.body.table_z_B;
  const learning::ShapeImage shape = learning::ShapeFromDepth(clean_frame_, clean_X_BC_, so, o->proto.centroid_px);
  const learning::GraspMap map = Network(human, object).Predict(shape);
  const learning::GraspPixel px = learning::GraspFromMap(shape, map);
  // No grasp pixel at all (nothing of the object in view) is the riskiest decision.
  const double tau = px.valid ? Estimator(human, object).Estimate(shape, map, px).tau : 1.0;
  const GateDecision gd = gate_.Decide(tau);
  io::GraspDecision d;
  d.index = gd.index;
  d.object = object;
  d.human = human;
  d.method = config_.trust.method;
  d.tau = tau;
  d.threshold = gd.threshold;
  d.ask = gd.ask;
  const std::optional<io::Grasp> g = GraspFor(human, object);
  d.has_grasp = g.has_value();
  if (g) d.grasp = *g;
  decisions_out_.push_back(d);
  decision_ = Decision{human, object, last_scene_s_, gd.ask, shape};
  Trace({{"trust", config_.trust.method}, {"object", object}, {"human", human}, {"decision", gd.index},
         {"tau", std::round(tau * 1e9) / 1e9}, {"threshold", gd.threshold}, {"act", gd.ask ? "ask" : "act"}});
  return gd.ask ? bt::Status::kFailure : bt::Status::kSuccess;
}

// --- The tick --------------------------------------------------------------------------------

io::AgentOutput IrlAgent::Tick(const io::Observation& obs, const io::Heard& heard) {
  io::AgentOutput out;
  trace_.clear();
  grasp_reports_.clear();
  decisions_out_.clear();
  last_obs_ = obs;
  const double now = obs.time_s;
  if (!started_) {
    motor_->Hold(obs);
    motor_->MoveJoints(q_observation_, obs, "to_observation");
    last_motion_ = "to_observation";
    started_ = true;
  }
  Sense(obs);
  Identify(obs, out);
  Listen(heard, now, out);
  Act(obs, out);
  out.command = motor_->Tick(obs);
  out.grasp_reports = grasp_reports_;
  out.decisions = decisions_out_;
  out.phase = pending_ ? std::string("ask:") + ImpasseName(pending_->type)
                       : request_ ? "request:" + ToString(*request_) + " " + motor_->Phase() : "idle";
  out.trace = trace_;
  out.look = NextLook();
  return out;
}

// --- Explanations, state, reports -------------------------------------------------------------

std::string IrlAgent::Explain(language::Intent intent) const {
  ExplanationInput in;
  if (request_) {
    in.request_text = last_request_text_;
    in.task = request_->task;
    in.object = request_->args.empty() ? "" : request_->args[0];
    if (const memory::SkillRecord* s = procedural_.Find(request_->task)) {
      for (const auto& st : s->steps) {
        std::vector<std::string> args = st.args;
        for (auto& a : args) {
          if (a == "?obj") a = in.object;
        }
        in.procedure.push_back(knowledge::ToString(knowledge::SkillStep{st.skill, args}));
      }
    }
    if (const auto g = semantic_.TaskGoal(request_->task)) {
      in.goal = knowledge::ToString(knowledge::Bind(*g, {{"?obj", in.object}}));
    }
  }
  if (tree_) {
    // The deepest running node, and its ancestors.
    const bt::Node* deepest = nullptr;
    int depth = -1;
    bt::ForEachNode(tree_->root(), [&](const bt::Node& n, int d) {
      if (n.IsRunning() && d > depth) {
        deepest = &n;
        depth = d;
      }
    });
    for (const bt::Node* n = deepest; n; n = n->parent()) in.running_path.insert(in.running_path.begin(), n->name());
  }
  if (const knowledge::Human* h = CurrentHuman()) {
    in.person_name = h->name;
    in.dominant_hand = h->dominant_hand;
  }
  if (!last_grasp_human_.empty()) {
    const int tag = std::atoi(last_grasp_human_.substr(6).c_str());
    if (const knowledge::Human* h = semantic_.FindHuman(tag)) in.preference_owner = h->name;
    in.preference_part = last_grasp_part_;
  }
  if (pending_) {
    in.pending_question = ImpasseName(pending_->type);
    in.pending_about = pending_->about;
  }
  switch (intent) {
    case language::Intent::kWhy: return ExplainWhy(in);
    case language::Intent::kHow: return ExplainHow(in);
    default: return ExplainWhat(in);
  }
}

json IrlAgent::SaveState() const {
  json parts = json::array();
  for (const auto& [key, word] : part_words_) parts.push_back({{"human", key.first}, {"object", key.second}, {"part", word}});
  return {{"format", "irlbench-agent-state"}, {"version", 1}, {"semantic", semantic_.ToJson()},
          {"procedural", procedural_.ToJson()}, {"perceptual", perceptual_.ToJson()}, {"part_words", parts}};
}

void IrlAgent::LoadState(const json& state) {
  namespace jc = memory::json_check;
  jc::Keys(state, {"format", "version", "semantic", "procedural", "perceptual", "part_words"}, "");
  if (jc::String(state, "format", "") != "irlbench-agent-state") jc::Fail("/format", "expected \"irlbench-agent-state\"");
  if (jc::Integer(state, "version", "") != 1) jc::Fail("/version", "expected 1");
  auto prefixed = [](const std::string& prefix, auto&& f) {
    try {
      return f();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(prefix + std::string(e.what()).substr(std::string(e.what()).rfind("(root)", 0) == 0 ? 6 : 0));
    }
  };
  // The members first: a missing one is an error at the root, not inside it.
  const json& sem_json = jc::Member(state, "semantic", "");
  const json& proc_json = jc::Member(state, "procedural", "");
  const json& perc_json = jc::Member(state, "perceptual", "");
  jc::Member(state, "part_words", "");
  memory::SemanticMemory sem = prefixed("/semantic", [&] { return memory::SemanticMemory::FromJson(sem_json); });
  memory::ProceduralMemory proc = prefixed("/procedural", [&] { return memory::ProceduralMemory::FromJson(proc_json); });
  memory::PerceptualMemory perc = prefixed("/perceptual", [&] { return memory::PerceptualMemory::FromJson(perc_json); });
  // The prior skills must be there, and every tree must load.
  for (const char* prior : {"pickup", "putin"}) {
    const memory::SkillRecord* s = proc.Find(prior);
    if (!s || !s->prior) jc::Fail("/procedural", std::string("the prior skill \"") + prior + "\" is missing");
  }
  for (const auto& [name, s] : proc.skills()) {
    if (!s.prior) {
      for (std::size_t i = 0; i < s.steps.size(); ++i) {
        if (!proc.Find(s.steps[i].skill) || s.steps[i].skill == name) {
          jc::Fail("/procedural", "skill \"" + name + "\" step " + std::to_string(i) + " uses an unknown skill");
        }
      }
      continue;
    }
    try {
      bt::NodeFromJson(BindVariables(s.tree, {{"?obj", "x"}, {"?loc", "hand"}, {"?human", "human_0"}}), *registry_);
    } catch (const std::exception& e) {
      jc::Fail("/procedural", "skill \"" + name + "\" tree does not load: " + e.what());
    }
  }
  // Learning a grasp grows pickup's grasp_by_preference fallback (AddHumanBranch): it must be there.
  try {
    json pickup = proc.Find("pickup")->tree;
    AddHumanBranch(&pickup, "human_probe");
  } catch (const std::exception& e) {
    jc::Fail("/procedural", std::string("skill \"pickup\" cannot take a person's branch: ") + e.what());
  }
  for (const auto& [key, m] : perc.affordances()) {
    if (m.method != "cnn") continue;
    const std::string pair = "(" + key.first + ", " + key.second + ")";
    try {
      learning::AffordanceModel::Load(m.weights);
    } catch (const std::exception& e) {
      jc::Fail("/perceptual/affordances", "the network of " + pair + " does not load: " + e.what());
    }
    try {
      for (const std::string& b : m.examples) learning::DecodeExample(b);
      for (const std::string& b : m.failed_grasps) learning::DecodeExample(b);
      for (const std::string& b : m.trust_nets) learning::TrustNet::Load(b);
    } catch (const std::exception& e) {
      jc::Fail("/perceptual/affordances", "the dataset or trust networks of " + pair + " do not load: " + e.what());
    }
  }
  std::map<std::pair<std::string, std::string>, std::string> parts;
  const json& pw = jc::Array(jc::Member(state, "part_words", ""), "/part_words");
  for (std::size_t i = 0; i < pw.size(); ++i) {
    const std::string p = "/part_words/" + std::to_string(i);
    jc::Keys(pw[i], {"human", "object", "part"}, p);
    parts[{jc::String(pw[i], "human", p), jc::String(pw[i], "object", p)}] = jc::String(pw[i], "part", p);
  }
  // Prior people of this scenario's configuration stay known.
  for (const knowledge::Human& h : config_.known_humans) {
    if (!sem.FindHuman(h.tag_id)) sem.UpsertHuman(h, "prior");
  }
  semantic_ = std::move(sem);
  procedural_ = std::move(proc);
  perceptual_ = std::move(perc);
  part_words_ = std::move(parts);
  networks_.clear();
  estimators_.clear();
}

json IrlAgent::KnowledgeReport() const {
  json humans = json::array();
  for (const auto& [tag, h] : semantic_.humans()) {
    humans.push_back({{"human", h.Key()}, {"name", h.name}, {"dominant_hand", h.dominant_hand}});
  }
  json objects = json::array();
  for (const auto& [word, a] : perceptual_.appearances()) objects.push_back(word);
  json tasks = json::array();
  for (const auto& [name, s] : procedural_.skills()) {
    if (s.prior) continue;
    json steps = json::array();
    for (const auto& st : s.steps) steps.push_back(knowledge::ToString(st));
    const auto g = semantic_.TaskGoal(name);
    tasks.push_back({{"task", name + "(?obj)"}, {"goal", g ? knowledge::ToString(*g) : ""}, {"steps", steps}});
  }
  json prefs = json::array();
  for (const auto& [key, m] : perceptual_.affordances()) {
    const auto it = part_words_.find(key);
    prefs.push_back({{"human", key.first}, {"object", key.second}, {"method", m.method},
                     {"part_word", it == part_words_.end() ? "" : it->second},
                     {"demonstrations", m.demos.size()}});
  }
  return {{"learned_this_episode", learned_},
          {"known", {{"humans", humans}, {"objects", objects}, {"tasks", tasks}, {"grasp_preferences", prefs}}},
          {"memory_sizes", {{"semantic_concepts", semantic_.concepts().size()},
                            {"working_entities", working_.entities().size()},
                            {"working_predicates", working_.predicates().size()},
                            {"episodic_episodes", episodic_.episodes().size()},
                            {"procedural_skills", procedural_.skills().size()}}}};
}

json IrlAgent::SkillTrees() const {
  json out = json::object();
  for (const auto& [name, s] : procedural_.skills()) {
    std::vector<std::string> args;
    for (const auto& p : s.params) args.push_back(p);
    out[name] = ExpandSkill(name, args, procedural_, semantic_, "?human");
  }
  return out;
}

}  // namespace irl::agent::irl
