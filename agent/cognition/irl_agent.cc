// IrlAgent: construction with the prior knowledge (table 6.2), the output helpers, the
// request queue and its behaviour tree, and the tick that runs one observation through
// Sense -> Identify -> Listen -> Act (the other members live in the files named in
// irl_agent.h).
#include "agent/cognition/irl_agent.h"

#include <cstdio>
#include <stdexcept>

#include "agent/bt/serialization.h"
#include "agent/geometry/kinematics.h"
#include "sim/io/seed.h"

namespace irl::agent::cognition {
using nlohmann::json;

namespace {

constexpr int kMaxAsksPerItem = 4;            // asks of one item (impasse or question), then the agent gives up the request

std::string Fixed3(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.3f", v);
  return b;
}

}  // namespace

IrlAgent::IrlAgent(const IrlAgentConfig& config)
    : config_(config),
      model_(std::make_unique<geometry::RobotModel>(config.body.urdf_path)),
      prior_lexicon_(language::Lexicon::Load(VocabularyFile(config))),
      parser_(prior_lexicon_, config.parser),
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
  InstallBinModule();
  if (config_.bin) RefreshVocabulary();  // the binpick skill's words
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
  regrasp_object_.clear();
  put_back_ = false;
  decision_.reset();
  bin_seen_empty_ = false;  // a bin is judged empty only by a look during this request
  RebuildTree();
  Trace({{"request_started", ToString(*request_)}});
}

void IrlAgent::FinishRequest(bool achieved, const std::string& text, double now, io::AgentOutput& out) {
  const std::string about = request_ ? ToString(*request_) : "";
  Say(text, "done", now, out, about);
  word_denials_ = 0;
  Trace({{"request_finished", about}, {"achieved", achieved}});
  if (tree_) {
    tree_->Halt();
    tree_->RemoveObserver(&recorder_);
  }
  tree_.reset();
  // A request that ends on a failed grasp leaves the empty gripper where it lifted: back to the
  // observation pose, the only place the scene model is refreshed (else the next request would
  // look for its object in the scene seen before that grasp).
  if (!achieved && held_object_.empty() && last_motion_ == "grasp" && !motor_->Busy()) {
    motor_->MoveJoints(q_observation_, last_obs_, "to_observation");
    last_motion_ = "to_observation";
    scene_fresh_ = false;
  }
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
  if (pending_ && request_ && pending_->asked > kMaxAsksPerItem) {  // no usable answer: stop asking
    pending_.reset();
    FinishRequest(false, "Sorry, I give up " + ToString(*request_) + ".", now, out);
  }
  if (pending_ && held_ && pending_->asked > kMaxAsksPerItem) {  // a held request: drop it
    const std::string text = *held_;
    pending_.reset();
    held_.reset();
    Say("Sorry, I give up \"" + text + "\".", "done", now, out);
  }
  if (pending_ && now - pending_->asked_s > config_.answer_timeout_s) {
    const Pending p = *pending_;
    Ask(p.type, p.about, now, out);  // nobody answered: ask again
    pending_->goal = p.goal;
    pending_->goal_object = p.goal_object;
  }
  if (!request_ && !pending_ && !queue_.empty()) {
    const Request r = queue_.front();
    queue_.pop_front();
    StartRequest(r, now, out);
  }
  if (!request_ || pending_ || !tree_ || AskRegrasp(now, out)) return;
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
  // While the bin skill clears the bin, its clearer commands the arm (bin_skill.cc).
  out.command = bin_clearer_ && !bin_clearer_->Done() ? bin_clearer_->Tick(obs) : motor_->Tick(obs);
  out.grasp_reports = grasp_reports_;
  out.decisions = decisions_out_;
  out.phase = pending_ ? std::string("ask:") + ImpasseName(pending_->type)
                       : request_ ? "request:" + ToString(*request_) + " " +
                                        (bin_clearer_ ? "bin:" + bin_clearer_->Phase() : motor_->Phase())
                                  : "idle";
  out.trace = trace_;
  out.look = NextLook();
  return out;
}

}  // namespace irl::agent::cognition
