// The Interactive Robot Learning agent (thesis chapters 3 and 6, figures 3.7-3.8): it
// identifies the person in front of it by their ArUco tag, understands requests by speech,
// runs them as behaviour trees built from its procedural memory, and, when a condition of
// the tree fails for lack of knowledge (an impasse), asks for exactly that knowledge,
// learns it (semantic, procedural, perceptual memory) and resumes.
//
// It knows only what a real robot would: its URDF, its cameras' intrinsics and poses
// (hand-eye, the calibrated scene camera), what it senses (io::Observation) and hears
// (io::Heard), and its prior knowledge (table 6.2: pickup and putin as trees, the people
// in its database). Frames: B = robot base (metres, radians).
//
// The members are defined by job: irl_agent.cc (construction, requests and their tree, the
// tick), scene_model.cc (sensing, the scene model, where to look), dialogue.cc (questions,
// identification, listening, answers, explanations), grasp_learning.cc (grasps from the
// learned preferences, training from demonstrations), agent_leaves.cc (the skill leaves'
// conditions and actions), agent_state.cc (state save/load, reports), word_learning.cc (the
// vocabulary: prior words and the words people teach), bin_skill.cc (the bin-picking skill).
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <utility>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "agent/agent.h"
#include "agent/bt/observer.h"
#include "agent/bt/tree.h"
#include "agent/cognition/impasse.h"
#include "agent/cognition/skill_context.h"
#include "agent/cognition/skill_library.h"
#include "agent/cognition/trust_gate.h"
#include "agent/knowledge/human.h"
#include "agent/language/hearing_merge.h"
#include "agent/language/utterance_parser.h"
#include "agent/learning/affordance_learner.h"
#include "agent/learning/grasp_pipeline.h"
#include "agent/learning/trust_uncertainty.h"
#include "agent/memory/episodic_memory.h"
#include "agent/memory/perceptual_memory.h"
#include "agent/memory/procedural_memory.h"
#include "agent/memory/semantic_memory.h"
#include "agent/memory/working_memory.h"
#include "agent/learning/bin_q_learner.h"
#include "agent/motion/bin_clearer.h"
#include "agent/motion/bin_layout.h"
#include "agent/motion/motor_controller.h"
#include "agent/perception/proto_object_detector.h"
#include "sim/io/types.h"

namespace irl::agent::cognition {

struct IrlAgentConfig {
  AgentConfig body;                                   // URDF, table, workspace, seed
  Eigen::Isometry3d X_BS = Eigen::Isometry3d::Identity();  // scene camera (optical frame) in B
  language::ParserOptions parser;
  // The prior vocabulary (agent/language/lexicon.h): assets/agent/vocabulary.json. Empty: the
  // file agent/vocabulary.json of the assets folder that holds the URDF's folder.
  std::string vocabulary_file;
  std::vector<knowledge::Human> known_humans;         // prior knowledge: the database of people
  double answer_timeout_s = 20.0;                     // a question unanswered this long is asked again
  // How a person's grasp preference is learned from their demonstrations: "cnn" (the
  // affordance network of agent/learning/, thesis 4.3) or "demonstrated_point" (a stand-in
  // that re-applies the demonstrated point; kept for comparison).
  memory::AffordanceMethod affordance_method = memory::AffordanceMethod::kCnn;
  std::string encoder_file;   // assets/learning/encoder.pt (the pretrained encoder)
  // Fresh augmented tuples per example and epoch of a first training (x 2 epochs): the agent
  // learns a (person, object) from one lesson, and 1600 x 2 keeps the CI suite's grasps
  // (give_h1_h2_noisy_speech has a prohibited contact with 800).
  int train_tuples_per_demonstration = 1600;
  // Act or ask on grasps: the trust method and its tau_thresh schedule. "none" (the
  // default) trusts every grasp, as the agent of chapter 6 did.
  TrustConfig trust;
  // The bin-picking module (thesis 4.2, docs/bin_picking.md): a robot installed at a bin has
  // its calibration and the prior skill binpick, which runs the Q-network saved in
  // bin_model_file (learning::BinQLearner bytes, assets/agent/bin_q_small.pt) greedily, at most
  // bin_max_moves moves a request. No bin: no binpick skill.
  std::optional<BinLayout> bin;
  std::string bin_model_file;
  int bin_max_moves = 15;
};

// The prior vocabulary file of a configuration (IrlAgentConfig::vocabulary_file or its default).
std::string VocabularyFile(const IrlAgentConfig& config);

// What the agent perceived this tick (from its own detectors).
struct Percepts {
  std::vector<int> tag_ids;                   // ArUco ids seen by the wrist camera
  std::optional<Eigen::Vector3d> thumb_B;     // fingertip markers, sphere centres
  std::optional<Eigen::Vector3d> index_B;
  std::optional<Eigen::Vector3d> left_hand_B;   // the person's hands (scene camera)
  std::optional<Eigen::Vector3d> right_hand_B;
};

// An object of the scene as the agent knows it: a proto-object and the word it recognised.
struct SceneObject {
  perception::ProtoObject proto;
  std::string word;      // "" if not recognised
  double distance = 0;   // appearance distance to the recognised word's model
};

class IrlAgent : public SkillContext {
 public:
  explicit IrlAgent(const IrlAgentConfig& config);
  ~IrlAgent() override;

  io::AgentOutput Tick(const io::Observation& obs, const io::Heard& heard);

  // The agent state (memories) as JSON, and back. LoadState throws io::JsonInputError (the
  // key path, e.g. "semantic.humans[0].tag_id", and what is wrong) on a malformed state and
  // leaves the agent unchanged.
  nlohmann::json SaveState() const;
  void LoadState(const nlohmann::json& state);
  // The bin module's Q-network (part of the agent state: "bin_q_network"); null without a bin.
  const learning::BinQLearner* bin_learner() const { return bin_learner_.get(); }

  // For result.json: what was learned this episode (table 6.3 as data), the skills as
  // behaviour-tree JSON, the memories' sizes.
  nlohmann::json KnowledgeReport() const;
  nlohmann::json SkillTrees() const;

  // The explanation of the current behaviour (what / why / how), as the agent would say it.
  std::string Explain(language::Intent intent) const;

  // SkillContext: the skill leaves (skill_leaves.h) on this agent (agent_leaves.cc).
  bool KnowsHuman() override;
  bool KnowsGoal(const std::string& task) override;
  bool KnowsObject(const std::string& object) override;
  bool GoalHolds(const std::string& goal) override;
  bool IsHolding(const std::string& object) override;
  bool IsHoldingSomething() override;
  bool SeesObject(const std::string& object) override;
  bool IsHuman(const std::string& human) override;
  bool HasAffordance(const std::string& human, const std::string& object) override;
  bool Delivered(const std::string& location) override;
  bool BinEmpty(const std::string& location) override;
  bt::Status TrustsGrasp(const std::string& human, const std::string& object, double now_s, bool first) override;
  bt::Status Grasp(const std::string& human, const std::string& object, double now_s, bool first) override;
  bt::Status MoveTo(const std::string& location, double now_s, bool first) override;
  bt::Status OpenGripper(double now_s, bool first) override;
  bt::Status Retreat(double now_s, bool first) override;
  bt::Status ClearBin(const std::string& location, double now_s, bool first) override;
  void HaltAction(const std::string& type, double now_s) override;

  const memory::SemanticMemory& semantic() const { return semantic_; }
  const memory::ProceduralMemory& procedural() const { return procedural_; }
  const memory::PerceptualMemory& perceptual() const { return perceptual_; }
  const memory::WorkingMemory& working() const { return working_; }
  const memory::EpisodicMemory& episodic() const { return episodic_; }
  const std::vector<SceneObject>& scene() const { return scene_; }
  // The words it understands now: the prior vocabulary and the words people taught it.
  const language::Lexicon& vocabulary() const { return parser_.lexicon(); }

  // For the pictures of the replay page only (runner/episode/decision_picture.h): what the grasp
  // pipeline saw and chose at the last act-or-ask decision (io::GraspDecision::index), and the
  // last (I, L) example the network of that (person, object) learned from, when kept. Nothing
  // grades with it: every verdict comes from the world (DESIGN.md §2).
  struct DecisionIntermediates {
    int index = -1;
    learning::PipelineGrasp run;
    std::optional<learning::TrainingExample> example;
    // The executed jaw-closing direction in the crop, atan2(d row, d col); none without a grasp.
    std::optional<double> closing_angle_crop_rad;
  };
  std::optional<DecisionIntermediates> LastDecisionIntermediates() const;

 private:
  struct Pending {
    ImpasseType type = ImpasseType::kUnclearSpeech;
    std::string about;
    double asked_s = 0.0;
    int asked = 1;  // times this question was asked in a row (answered wrongly, or not at all)
    // Keyboard answers (unknown human).
    std::string name, dominant_hand;
    // Demonstrations under way (missing affordance).
    std::vector<memory::AffordanceDemo> demos;
    std::string part_word;  // "by the head": the part named with the authorised demonstration
    // A new task word's goal awaiting the answer to "is it the same as ...?" (synonym).
    std::optional<knowledge::Goal> goal;
    std::string goal_object;  // the object word it was stated with
    // The question a contradiction interrupted (unknown_object or unknown_word).
    ImpasseType origin = ImpasseType::kUnknownObject;
  };

  void Sense(const io::Observation& obs);
  bool ExpectsFingers() const;  // a pointing or grasp demonstration is awaited
  io::Look NextLook() const;    // the cameras Sense() will read on the next tick
  void Identify(const io::Observation& obs, io::AgentOutput& out);
  void Listen(const io::Heard& heard, double now, io::AgentOutput& out);
  void HandleAnswer(const language::ParsedUtterance& u, double now, io::AgentOutput& out);
  // Speech repair (speech_repair.cc): the utterance understood from this hearing and the
  // failed hearings before it, or none (the agent asked to repeat, asked a targeted question,
  // or gave up).
  std::optional<language::ParsedUtterance> Understand(const io::Speech& s, double now, io::AgentOutput& out);
  void AskTargeted(double now, io::AgentOutput& out);
  bool AnswersPending(const language::ParsedUtterance& u) const;  // a complete answer to pending_
  // To a demonstration: a part named with no verb, no "not" ("it here by the handle"), the
  // authorised area "take it here by the handle" with its verb lost.
  bool NamesAuthorisedPart(const language::ParsedUtterance& u) const;
  // A request for a known skill or task with as many arguments as it has parameters (fewer:
  // IncompleteRequest, "give" with its object lost).
  bool CompleteRequest(const language::ParsedUtterance& u) const;
  bool IncompleteRequest(const language::ParsedUtterance& u) const;
  // Object words alone after a failed hearing of a request without its object: the two heard as
  // one complete request (speech_repair.cc), or nothing.
  std::optional<language::ParsedUtterance> CompletedByObjects(const language::ParsedUtterance& u,
                                                              const language::UtteranceParser& listening);
  // Some object in view has no word yet: a word outside the vocabulary may name it.
  bool MayNameNewObject() const;
  // To "please point at the X": the fingertip on an object without a word, and words that hold
  // nothing but function words and at most one word outside the vocabulary ("this is the
  // gift"): the pointing answers, the word heard is X misheard (speech_repair.cc).
  bool PointingAnswers(const std::string& text) const;
  void GiveUpUnderstanding(double now, io::AgentOutput& out);
  // Word learning (word_learning.cc): the vocabulary is the prior one plus the words of the
  // semantic memory; a request with words outside it is held while the agent asks about them.
  void RefreshVocabulary();
  language::UtteranceParser ListeningParser() const;  // parser_, plus the word of a pending pointing
  void HearRequest(const language::ParsedUtterance& u, double now, io::AgentOutput& out);
  void HandleWordAnswer(const language::ParsedUtterance& u, double now, io::AgentOutput& out);
  void RehearHeld(double now, io::AgentOutput& out);
  // "no, I said give screwdriver" to a question about a word: the words after the denial.
  std::optional<std::string> Denial(const std::string& text) const;
  void LearnTask(const std::string& word, const std::optional<knowledge::Goal>& goal, const std::string& object,
                 double now, io::AgentOutput& out);
  // The scene object the index fingertip points at (within kPointingRadiusM), or none.
  const SceneObject* PointedObject() const;
  void LearnObject(const std::string& word, const SceneObject& o, double now, io::AgentOutput& out);
  // Speech against gesture (docs/dialogue.md): `word` said while pointing at `o`, which the
  // agent recognises as another word. Asks which is meant ("contradiction") and returns true;
  // false if nothing contradicts the word.
  bool AskIfContradicted(const std::string& word, const SceneObject& o, ImpasseType origin, double now,
                         io::AgentOutput& out);
  void HandleContradiction(const language::ParsedUtterance& u, double now, io::AgentOutput& out);
  void CancelRequest(double now);  // a misheard request: dropped without a word to the person
  // Repair (repair.cc, docs/dialogue.md "Mistakes and repair"): "stop", "you are wrong" during a
  // grasp or after it, "no, not there" during a grasp demonstration, "that is not the <word>[, it is the <word>]". True if `s` was one (and
  // was handled); the other speech goes on to Understand.
  bool HearRepair(const io::Speech& s, double now, io::AgentOutput& out);
  // The words may be a take-back (repair.cc's marker words: "stop", "there", "wrong", "not the"):
  // such a hearing is never taken on context alone (speech_repair.cc).
  bool MayBeTakeBack(const std::vector<std::string>& words) const;
  void HandleRepairAnswer(const language::ParsedUtterance& u, double now, io::AgentOutput& out);
  // The object word `wrong` is withdrawn from the memories; what was learned under it (the
  // appearance seen at the pointing, grasp preferences) goes to `right` if not "".
  void WithdrawObjectWord(const std::string& wrong, const std::string& right, double now, io::AgentOutput& out);
  // The grasp preference (human, object) is withdrawn from the memories.
  void WithdrawGrasp(const std::string& human, const std::string& object, double now);
  // A grasp rejected while it ran is asked for again once the arm is back at the observation
  // pose with a fresh scene; true while that question is still to come (the tree waits).
  bool AskRegrasp(double now, io::AgentOutput& out);
  // Before that, the object the fingers closed on is put back where the grasp took it (once at
  // rest); true while it is under way.
  bool PutBack(double now, io::AgentOutput& out);
  void Act(const io::Observation& obs, io::AgentOutput& out);
  void StartRequest(const Request& r, double now, io::AgentOutput& out);
  void RebuildTree();
  void Ask(ImpasseType type, const std::string& about, double now, io::AgentOutput& out);
  void Say(const std::string& text, const std::string& act, double now, io::AgentOutput& out,
           const std::string& about = "");
  void Trace(nlohmann::json entry);
  void FinishRequest(bool achieved, const std::string& text, double now, io::AgentOutput& out);
  std::optional<Impasse> FindImpasse() const;
  const knowledge::Human* CurrentHuman() const;
  std::string CurrentHumanKey() const;
  const SceneObject* FindInScene(const std::string& word) const;
  std::optional<io::Grasp> GraspFor(const std::string& human_key, const std::string& object) const;
  // The learned network's grasp pipeline (its default, gripper-aware rule) on the clean frame;
  // none unless (person, object) has a network and the object is in the scene.
  std::optional<learning::PipelineGrasp> LearnedGrasp(const std::string& human_key, const std::string& object) const;
  // The (I, L) example of demonstrations on object o as it lies now (the clean frame).
  learning::TrainingExample DemonstrationExample(const std::vector<memory::AffordanceDemo>& demos,
                                                 const SceneObject& o) const;
  // Learns (person, object) from a finished demonstration: a new network (first teaching), or
  // with a trust method after an uncertain prediction the dataset grows by the new example and
  // the network trains on it from its current weights; then the trust networks recalibrate.
  // Returns the model for memory and fills the report (deterministic figures only).
  memory::AffordanceModel LearnGrasp(const std::string& human_key, const std::string& object,
                                     const std::vector<memory::AffordanceDemo>& demos, const SceneObject& o,
                                     bool refine, double now, nlohmann::json* report) const;
  // Preference reuse (preference_reuse.cc): the other person whose network of the object agrees
  // best with these demonstrations (agent/learning/preference_agreement.h), none if no network
  // agrees or the method has no network; *report lists every comparison.
  std::optional<std::string> MatchingPreference(const std::string& human_key, const std::string& object,
                                                const std::vector<memory::AffordanceDemo>& demos,
                                                const SceneObject& o, nlohmann::json* report) const;
  // Closes the grasp lesson p by giving human_key owner_key's model of the object (no training).
  void ReusePreference(const std::string& human_key, const std::string& owner_key, const Pending& p,
                       const nlohmann::json& comparison, double now, io::AgentOutput& out);
  // The trust networks of a model, trained on its calibration set (held-out views of the
  // dataset + sensed failed grasps); empty for a method that needs none.
  std::vector<std::string> Recalibrate(const std::string& human_key, const std::string& object,
                                       const learning::AffordanceModel& net, const memory::AffordanceModel& m,
                                       nlohmann::json* report) const;
  const learning::AffordanceModel& Network(const std::string& human_key, const std::string& object) const;
  const learning::TrustEstimator& Estimator(const std::string& human_key, const std::string& object) const;
  // The trust method's calibration refitted to the agent's own sensed grasps of the model (held =
  // right, dropped = wrong): Platt scaling of the method's logit on those grasps' decisions, none
  // when the method has no logit (map_value, contact_check), no grasp was sensed or the refit is off.
  std::optional<learning::PlattScaling> SensedCalibration(const std::string& human_key, const std::string& object) const;
  std::string HandWord() const;  // "your right hand"
  bool AtObservation() const;
  int EntityFor(memory::EntityKind kind, const std::string& name);
  // The bin module (bin_skill.cc): its Q-network and skill, when the configuration has a bin.
  void InstallBinModule();
  learning::BinQOptions BinLearnerOptions() const;
  // The agent state's "bin_q_network" (Base64 of BinQLearner::SaveBytes), and back: the learner
  // of state["bin_q_network"], null when the state has none; throws io::JsonInputError at
  // "bin_q_network" for bytes that are not such a learner.
  std::string SaveBinState() const;
  std::unique_ptr<learning::BinQLearner> LoadBinState(const nlohmann::json& state) const;
  void TraceBinMoves(bool all);  // the finished moves of the running clearing, into the trace
  void HaltBinClearing();
  std::string Learned(double now) const;  // "human_1 at 12.300 s"

  IrlAgentConfig config_;
  std::unique_ptr<geometry::RobotModel> model_;
  std::unique_ptr<MotorController> motor_;
  io::JointVector q_observation_{};
  language::Lexicon prior_lexicon_;  // assets/agent/vocabulary.json
  language::UtteranceParser parser_;  // prior_lexicon_ + the words of semantic_
  memory::SemanticMemory semantic_;
  memory::ProceduralMemory procedural_;
  memory::PerceptualMemory perceptual_;
  memory::WorkingMemory working_;
  memory::EpisodicMemory episodic_;

  // Perception.
  Percepts percepts_;
  std::vector<SceneObject> scene_;
  io::RgbdFrame clean_frame_;      // the last wrist frame of the scene model (no props in view)
  Eigen::Isometry3d clean_X_BC_ = Eigen::Isometry3d::Identity();
  // Trained networks by (person, object), loaded from the perceptual memory's bytes once.
  mutable std::map<std::pair<std::string, std::string>, learning::AffordanceModel> networks_;
  mutable std::map<std::pair<std::string, std::string>, std::unique_ptr<learning::TrustEstimator>> estimators_;
  bool scene_fresh_ = false;       // refreshed at the observation pose since the last motion
  double last_scene_s_ = -1.0;     // when the scene model was last refreshed
  std::string last_motion_ = "";   // label of the last motor program started
  bool started_ = false;
  bool stopping_ = false;          // the tree is being halted by a "stop" (HaltAction traces it)
  // The last lesson ("you are wrong" withdraws it, repair.cc): a grasp preference (human, object)
  // or an object word (human "").
  struct Lesson {
    std::string human, object;
  };
  std::optional<Lesson> last_lesson_;

  // Interaction.
  int current_tag_ = -1;           // the person in front of the robot (-1: nobody identified)
  std::optional<Pending> pending_;
  // The failed hearings of the utterance being repaired (speech_repair.cc).
  struct SpeechRepair {
    std::vector<language::Hearing> hearings;
    language::MergedHearing merged;
    int repeats_asked = 0;
    int targeted_asked = 0;
    bool awaiting_targeted = false;
    int slot = -1;  // the position asked for; -1: a confirmation of the merged words
  };
  std::optional<SpeechRepair> repair_;
  // A request heard with words outside the vocabulary, held while the agent asks about them.
  std::optional<std::string> held_;
  int word_denials_ = 0;  // "no, I said ..." in a row: the words asked about were misheard
  std::set<std::string> misheard_;  // words a person denied saying: never taken for new words
  std::deque<Request> queue_;
  std::optional<Request> request_;
  std::unique_ptr<bt::NodeRegistry> registry_;
  std::unique_ptr<bt::Tree> tree_;
  bt::StatusRecorder recorder_;
  std::size_t recorder_seen_ = 0;
  std::vector<std::string> trace_;  // entries for this tick's output
  std::string last_request_text_;   // "give screwdriver", for explanations
  io::Observation last_obs_;

  // Actions in progress.
  std::string held_object_;        // the object in the gripper ("" if none)
  std::string delivered_to_;       // where the last released object went ("" after a pickup)
  std::string last_grasp_part_;    // the part word of the affordance used by the last grasp
  std::string last_grasp_human_;
  std::string regrasp_object_;     // a grasp rejected while it ran, to be shown again ("" if none)
  bool put_back_ = false;          // ... and the object it took is to be put back first

  int action_stage_ = 0;           // progress inside a multi-tick action
  Eigen::Vector3d target_B_{0, 0, 0};  // MoveTo target (TCP), m
  double move_started_s_ = 0.0;
  std::vector<io::GraspReport> grasp_reports_;  // finished this tick
  std::map<std::string, int> asks_;             // questions per impasse item, this request
  // The part word said with a person's authorised demonstration ("by the head").
  std::map<std::pair<std::string, std::string>, std::string> part_words_;

  // Act or ask on grasps (trust_gate.h).
  TrustGate gate_;
  struct Decision {
    std::string human, object;
    double scene_s = -1.0;      // the scene model it was made on (last_scene_s_)
    bool ask = false;
    learning::ShapeImage shape;  // what the network saw
  };
  std::optional<Decision> decision_;              // the last decision (a failing branch re-asks it)
  struct ExecutedGrasp {
    std::string human, object;
    learning::ShapeImage shape;  // what the network saw when it chose the grasp under way
  };
  std::optional<ExecutedGrasp> executed_grasp_;   // the learned grasp under way, for its sensed outcome
  struct DecisionRun {
    int index = -1;
    std::string human, object;
    learning::PipelineGrasp run;
    std::optional<double> closing_angle_crop_rad;
  };
  std::optional<DecisionRun> last_decision_run_;  // LastDecisionIntermediates()
  std::vector<io::GraspDecision> decisions_out_;  // made this tick
  std::set<std::string> shown_this_request_;      // objects demonstrated during this request

  // Bin picking (bin_skill.cc).
  std::unique_ptr<learning::BinQLearner> bin_learner_;  // the bin module's Q-network
  std::unique_ptr<BinClearer> bin_clearer_;             // the clearing under way (it commands the arm)
  std::size_t bin_moves_traced_ = 0;
  bool bin_seen_empty_ = false;  // the last clearing of this request ended seeing the bin empty

  // Learned this episode (for the report).
  nlohmann::json learned_ = nlohmann::json::array();
};

}  // namespace irl::agent::cognition
