#include "operators/operator_crew.h"

#include "operators/pinch.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "sim/ground_truth.h"
#include "sim/io/seed.h"
#include "sim/state_edit.h"
#include "sim/world_builder.h"
#include "sim/world_spec.h"

namespace irl::operators {
namespace {

// Where a person holds things (W, metres). The person stands across the table at x = 1.6
// facing -x, so their right hand is at +y.
constexpr double kHandReadyX = 1.02;
constexpr double kHandReadyY = 0.22;
constexpr double kHandReadyZ = sim::kTableTopZ + 0.22;
constexpr double kPointAboveM = 0.035;     // index tip above the pointed object's centre
constexpr double kTagAboveTableM = 0.30;   // tag plate height when shown to the wrist camera
constexpr double kHoldBeforeSpeakingS = 0.8;
constexpr double kHoldAfterSpeakingS = 0.6;

constexpr double kPointClearanceM = 0.005;  // index tip above a tall object's top when pointing

// The highest point of an object lying as its model stands (m above the table): each part's
// centre height plus its vertical half-extent (lying cylinders and capsules: the radius).
double TopHeight(const sim::ObjectModel& m) {
  double top = 0.0;
  for (const sim::PartModel& p : m.parts) {
    const bool lying = std::abs(p.euler_deg[0]) > 45 || std::abs(p.euler_deg[1]) > 45;
    double half = p.size[0];
    switch (p.shape) {
      case sim::PartShape::kBox: half = p.size[2]; break;
      case sim::PartShape::kSphere: half = p.size[0]; break;
      case sim::PartShape::kEllipsoid: half = p.size[2]; break;
      case sim::PartShape::kCylinder: half = lying ? p.size[0] : p.size[1]; break;
      case sim::PartShape::kCapsule: half = lying ? p.size[0] : p.size[1] + p.size[0]; break;
    }
    top = std::max(top, p.pos[2] + half);
  }
  return top;
}

// Words outside the robot's vocabulary that STT noise substitutes.
const char* const kNoiseWords[] = {"crew", "drive", "gift", "wench", "french", "scroll", "hammock", "river"};

// The words of a phrase, lower case, without punctuation.
std::vector<std::string> LowerWords(const std::string& text) {
  std::string clean;
  for (unsigned char c : text) clean += std::isalnum(c) || c == '\'' || c == '-' ? static_cast<char>(std::tolower(c)) : ' ';
  std::istringstream in(clean);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += to.size()) {
    s.replace(pos, from.size(), to);
  }
  return s;
}

}  // namespace

OperatorCrew::OperatorCrew(InteractionSpec spec, std::uint64_t seed)
    : spec_(std::move(spec)),
      seed_(seed),
      speech_rng_(io::StreamSeed(seed, "operators.speech")),
      motion_rng_(io::StreamSeed(seed, "operators.motion")) {}

const OperatorSpec* OperatorCrew::Find(const std::string& id) const {
  for (const OperatorSpec& o : spec_.operators) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

Eigen::Vector3d OperatorCrew::Jitter(double sigma_m) {
  std::normal_distribution<double> n(0.0, sigma_m);
  const double x = n(motion_rng_), y = n(motion_rng_), z = n(motion_rng_);
  return {x, y, 0.3 * z};
}

std::string OperatorCrew::Fill(const std::string& phrase) const {
  return Replace(phrase, "{object}", request_object_word_);
}

io::Speech OperatorCrew::Noisy(const std::string& text, double now_s) {
  const OperatorSpec* op = Find(current_);
  const SpeechNoise noise = op ? op->speech : SpeechNoise{};
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::istringstream words(text);
  std::string w, heard;
  while (words >> w) {
    const double r = u(speech_rng_);
    if (r < noise.drop_prob) continue;
    if (r < noise.drop_prob + noise.substitution_prob) {
      w = kNoiseWords[static_cast<std::size_t>(u(speech_rng_) * std::size(kNoiseWords)) % std::size(kNoiseWords)];
    }
    heard += (heard.empty() ? "" : " ") + w;
  }
  io::Speech s;
  s.speaker = "operator:" + current_;
  s.text = heard;
  s.confidence = noise.confidence_min + (noise.confidence_max - noise.confidence_min) * u(speech_rng_);
  s.time_s = now_s;
  return s;
}

void OperatorCrew::Speak(const std::string& text, double now_s, bool remember) {
  const io::Speech heard = Noisy(text, now_s);
  out_speech_.push_back(heard);
  io::Speech said = heard;
  said.text = text;
  spoken_.push_back(said);
  if (remember) last_said_ = text;
}

void OperatorCrew::Say(const std::string& text, double at_s, bool remember) {
  Act a;
  a.at_s = at_s;
  a.kind = Act::Kind::kSay;
  a.text = text;
  a.remember = remember;
  acts_.push_back(a);
}

int OperatorCrew::ObjectIndexForWord(const sim::World& world, const std::string& word) const {
  for (std::size_t i = 0; i < world.objects().size(); ++i) {
    if (taken_.size() > i && taken_[i]) continue;
    const std::string& id = world.objects()[i].id;
    const auto it = spec_.object_words.find(id);
    const std::string w = it != spec_.object_words.end() ? it->second : world.spec().objects[i].model.model;
    if (w == word) return static_cast<int>(i);
  }
  return -1;
}

std::string OperatorCrew::ModelOf(const sim::World& world, int object) const {
  return world.spec().objects.at(object).model.model;
}

bool OperatorCrew::PinchPoints(const sim::World& world, const sim::SimState& state, int object,
                               const std::string& part, Eigen::Vector3d* thumb_W, Eigen::Vector3d* index_W) {
  return operators::PinchPoints(world, state, object, part, [this] { return Jitter(0.0015); }, thumb_W, index_W);
}

void OperatorCrew::ShowTag(const sim::World& world, sim::SimState& state, bool show) {
  if (current_.empty()) return;
  const std::string body = sim::TagBodyName(current_);
  if (sim::MocapIndex(world, body) < 0) return;
  if (show) {
    const Eigen::Vector3d p(sim::kWorkspaceCentreX + 0.02, sim::kWorkspaceCentreY,
                            sim::kTableTopZ + kTagAboveTableM);
    sim::SetMocapPose(world, state, body, p + Jitter(0.003), Eigen::Quaterniond::Identity());
  } else {
    sim::ParkMocap(world, state, body);
  }
  tag_shown_ = show;
}

void OperatorCrew::HandsReady(const sim::World& world, sim::SimState& state) {
  for (const char* side : {"left", "right"}) {
    const std::string body = std::string("operator_") + side + "_hand";
    if (sim::MocapIndex(world, body) < 0) continue;
    const double y = std::string(side) == "right" ? kHandReadyY : -kHandReadyY;
    sim::SetMocapPose(world, state, body, Eigen::Vector3d(kHandReadyX, y, kHandReadyZ),
                      Eigen::Quaterniond::Identity());
  }
}

void OperatorCrew::StartStep(double now_s, const sim::World& world, sim::SimState& state) {
  const ScriptStep& s = spec_.script[step_];
  step_active_ = true;
  step_started_s_ = now_s;
  switch (s.kind) {
    case ScriptStep::Kind::kArrive:
      current_ = s.operator_id;
      HandsReady(world, state);
      ShowTag(world, state, true);
      break;
    case ScriptStep::Kind::kSay: {
      current_ = s.operator_id;
      Speak(s.text, now_s, true);
      if (!s.corrects.empty() || s.you_are_wrong) {
        SayCorrection(s, now_s);
        break;
      }
      // A request names its object: the last word the robot's vocabulary would ground.
      std::istringstream words(s.text);
      std::string w;
      if (!s.asks_explanation) {
        while (words >> w) {
          if (ObjectIndexForWord(world, w) >= 0) request_object_word_ = w;
        }
        const OperatorSpec* op = Find(current_);
        const TaskTeaching* tt = op ? ResolvedTeaching(*op, s.task) : nullptr;
        const bool hands_over = tt && tt->goal.size() >= 8 && tt->goal.compare(tt->goal.size() - 8, 8, " in hand") == 0;
        requests_.push_back({current_, s.text, now_s, false, "", 0.0, s.label, s.task, hands_over, s.objects});
        request_text_ = s.text;
        request_task_ = s.task;
        request_objects_ = s.objects;
        request_points_at_ = s.points_at;
        StartRequestMistakes(s, now_s);
      }
      break;
    }
    case ScriptStep::Kind::kReturn:
    case ScriptStep::Kind::kPlace: {
      EnsureObjectState(world);
      for (std::size_t i = 0; i < world.objects().size(); ++i) {
        const auto it = spec_.object_words.find(world.objects()[i].id);
        const bool match = s.kind == ScriptStep::Kind::kPlace
                               ? world.objects()[i].id == s.object_id
                               : taken_[i] && it != spec_.object_words.end() && it->second == s.text;
        if (!match) continue;
        const sim::ObjectInstance& inst = world.spec().objects[i];
        const TablePose at = s.pose ? *s.pose : TablePose{inst.x, inst.y, inst.yaw_deg};
        const double yaw = at.yaw_deg * M_PI / 180.0;
        const Eigen::Vector3d p_W(sim::kWorkspaceCentreX + at.x, sim::kWorkspaceCentreY + at.y, sim::kTableTopZ + 0.001);
        sim::PlaceObject(world, state, static_cast<int>(i), sim::YawPose(p_W, yaw));
        taken_[i] = false;
        break;
      }
      Advance(now_s);
      break;
    }
    case ScriptStep::Kind::kStow: {
      EnsureObjectState(world);
      for (std::size_t i = 0; i < world.objects().size(); ++i) {
        if (world.objects()[i].id != s.object_id || taken_[i]) continue;
        taken_[i] = true;
        ToShelf(world, state, i);
      }
      Advance(now_s);
      break;
    }
    case ScriptStep::Kind::kSensor:
      sensor_.sigma_m = s.depth_sigma_m;
      sensor_.edge_dropout = s.depth_edge_dropout;
      sensor_.speckle = s.depth_speckle;
      Advance(now_s);
      break;
    case ScriptStep::Kind::kStop:  // the request ended before the arm moved: never said
      Advance(now_s);
      break;
    case ScriptStep::Kind::kLeave:
      ShowTag(world, state, false);
      current_.clear();
      Advance(now_s);
      break;
  }
}

void OperatorCrew::EnsureObjectState(const sim::World& world) {
  const std::size_t n = world.objects().size();
  if (pad_contact_.size() == n) return;
  pad_contact_.assign(n, 0);
  taken_.assign(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    taken_[i] = std::find(spec_.stock.begin(), spec_.stock.end(), world.objects()[i].id) != spec_.stock.end();
  }
}

void OperatorCrew::ToShelf(const sim::World& world, sim::SimState& state, std::size_t object) {
  // Out of the cell, on a shelf behind the people (W), one slot per object put there.
  const sim::FreePose shelf = {2.6 + 0.25 * taken_count_, 1.5, 0.3, 1, 0, 0, 0};
  sim::PlaceObject(world, state, static_cast<int>(object), shelf);
  ++taken_count_;
}

void OperatorCrew::Setup(const sim::World& world, sim::SimState& state) {
  EnsureObjectState(world);
  for (std::size_t i = 0; i < world.objects().size(); ++i) {
    if (taken_[i]) ToShelf(world, state, i);
  }
}

void OperatorCrew::Advance(double now_s) {
  step_active_ = false;
  step_completed_s_ = now_s;
  ++step_;
  while (step_ < spec_.script.size() && concurrent_said_.count(step_)) ++step_;
}

void OperatorCrew::OnRobotSpeech(const io::Speech& s, double now_s, const sim::World& world,
                                 const sim::SimState& state) {
  if (step_active_ && step_ < spec_.script.size()) {
    const ScriptStep& st = spec_.script[step_];
    bool completes = false;
    if (st.kind == ScriptStep::Kind::kArrive && s.act == "greet") completes = true;
    if (st.kind == ScriptStep::Kind::kSay) {
      completes = st.asks_explanation ? s.act == "explain" : s.act == "done";
      if (!st.corrects.empty() || st.you_are_wrong) completes = true;  // a reply to the robot waits for its answer
    }
    if (completes) Advance(now_s);
  }
  if (s.act == "greet" && tag_shown_) acts_.push_back({now_s + 0.3, Act::Kind::kParkTag});
  if (s.act == "done") {
    for (auto it = requests_.rbegin(); it != requests_.rend(); ++it) {
      if (!it->finished) {
        it->finished = true;
        it->robot_outcome = s.text;
        it->finished_s = now_s;
        break;
      }
    }
  }
  if (s.act == "say" && s.text.rfind("OK, ", 0) == 0) step_unacknowledged_.clear();
  if (s.act == "say" && !demo_.empty()) OnDemoFeedback(s, now_s);
  if (s.act == "ask" && s.question != "unclear_speech" && s.question != "unclear_word") {
    demo_.clear();  // a new question (or the same one again) replaces a demonstration under way
    demo_stage_ = 0;
    acts_.erase(std::remove_if(acts_.begin(), acts_.end(), [](const Act& a) { return a.kind != Act::Kind::kShowTag; }),
                acts_.end());
    acts_.push_back({now_s, Act::Kind::kParkMarkers});
  }
  if (s.act == "ask") Answer(s, now_s, world, state);
}

void OperatorCrew::Answer(const io::Speech& q, double now_s, const sim::World& world, const sim::SimState& state) {
  const OperatorSpec* op = Find(current_);
  if (!op) return;
  const double t = now_s + op->reaction_s;
  const std::string& type = q.question;
  if (type == "repair") {
    AnswerRepair(q, now_s, world, state);
  } else if (type == "unclear_speech") {
    if (!last_said_.empty()) Say(last_said_, t);
  } else if (type == "unclear_word") {
    const std::vector<std::string> said = LowerWords(last_said_);
    if (q.about.rfind("confirm:", 0) == 0) {
      const std::vector<std::string> asked = LowerWords(q.about.substr(8));
      Say(asked == said ? "yes" : "no", t, false);
    } else if (q.about.rfind("after:", 0) == 0) {
      const std::string anchor = q.about.substr(6);
      std::size_t i = 0;
      if (!anchor.empty()) {
        const auto it = std::find(said.begin(), said.end(), anchor);
        i = it == said.end() ? said.size() : static_cast<std::size_t>(it - said.begin()) + 1;
      }
      if (i < said.size()) Say(said[i], t, false);
    }
  } else if (type == "unknown_human") {
    if (!tag_shown_) acts_.push_back({t, Act::Kind::kShowTag});
    acts_.push_back({t, Act::Kind::kType, "name=" + op->name});
    acts_.push_back({t + 0.5, Act::Kind::kType, "dominant_hand=" + op->dominant_hand});
  } else if (type == "unknown_goal") {
    if (const TaskTeaching* tt = ResolvedTeaching(*op, q.about)) {
      Say(Fill(tt->goal), t);
      RecordTaskLesson(q.about, "goal", Fill(tt->goal), t);
    }
  } else if (type == "unknown_procedure_step") {
    if (const TaskTeaching* tt = ResolvedTeaching(*op, q.about)) {
      // Asked again before the robot took the step ("OK, ..."): the same step again.
      const std::string key = op->id + ":" + q.about;
      std::size_t& k = steps_told_[key];
      if (step_unacknowledged_ == key && k > 0) --k;
      if (k < tt->steps.size()) {
        RecordTaskLesson(q.about, "step", Fill(tt->steps[k]), t);
        Say(Fill(tt->steps[k++]), t);
        step_unacknowledged_ = key;
      }
    }
  } else if (type == "synonym") {
    const std::size_t eq = q.about.find('=');
    const auto it = op->teaching.find(q.about.substr(0, eq));
    const bool same = eq != std::string::npos && it != op->teaching.end() && it->second.same_as == q.about.substr(eq + 1);
    Say(same ? "yes" : "no", t);
    RecordTaskLesson(q.about.substr(0, eq), "synonym", same ? "yes" : "no", t);
  } else if (type == "contradiction") {
    const std::string said = q.about.substr(0, q.about.find('='));
    const int obj = ObjectIndexForWord(world, said);
    if (obj < 0) return;
    PointAt(world, state, obj, "this is the " + said, t);
  } else if (type == "unknown_word" && q.about == request_task_ && !request_task_.empty()) {
    const TaskTeaching* tt = ResolvedTeaching(*op, q.about);
    Say(tt ? "a task, " + Fill(tt->goal) : "a task", t);
    if (tt) RecordTaskLesson(q.about, "goal", "a task, " + Fill(tt->goal), t);
  } else if ((type == "unknown_word" || type == "unknown_object") &&
             std::find(request_objects_.begin(), request_objects_.end(), q.about) == request_objects_.end() &&
             ObjectIndexForWord(world, q.about) < 0) {
    // Not a word of what they meant: the robot misheard them.
    Say("no, I said " + request_text_, t);  // a request to repeat repeats the denial
  } else if (type == "unknown_object" || type == "unknown_word") {
    int obj = MeantObject(world, q.about);
    if (obj < 0) return;
    if (!request_points_at_.empty()) {  // the scripted mistake: the wrong object, the right word
      const int wrong = ObjectIndexForWord(world, request_points_at_);
      request_points_at_.clear();
      if (wrong >= 0) obj = wrong;
    }
    PointAt(world, state, obj, (type == "unknown_word" ? "an object, this is the " : "this is the ") + q.about, t);
  } else if (type == "missing_affordance" || type == "uncertain_prediction") {
    const int obj = MeantObject(world, q.about);
    if (obj < 0) return;
    const auto pref = op->preferences.find(ModelOf(world, obj));
    if (pref == op->preferences.end() || pref->second.authorised.empty()) return;
    demo_.clear();
    if (WrongPartStage(world, state, obj, t)) {
      StartDemoStage(t);
      return;
    }
    const auto stage = [&](const std::string& part, const std::string& phrase) {
      DemoStage st;
      PinchPoints(world, state, obj, part, &st.thumb_W, &st.index_W);
      st.phrase = phrase;
      demo_.push_back(st);
    };
    stage(pref->second.authorised.front(), "take it here by the " + pref->second.authorised.front());
    if (!pref->second.prohibited.empty()) stage(pref->second.prohibited.front(), "not here");
    demo_final_phrase_ = "ok that is it";
    demo_stage_ = 0;
    StartDemoStage(t);
  }
}

void OperatorCrew::RecordTaskLesson(const std::string& asked_about, const std::string& kind, const std::string& said,
                                    double at_s) {
  // The task they mean is their request's (the robot's word for it may be a mishearing).
  task_lessons_.push_back({current_, request_task_.empty() ? asked_about : request_task_, kind, said, at_s});
}

void OperatorCrew::PointAt(const sim::World& world, const sim::SimState& state, int obj, const std::string& phrase,
                           double at_s) {
  const Eigen::Vector3d c = sim::BodyPose(world, state, world.objects()[obj].body).translation();
  DemoStage point;
  // Above the object's top, or a tall object (a bulb) would hide the fingertip inside it.
  const double above = std::max(kPointAboveM, TopHeight(world.spec().objects[obj].model) + kPointClearanceM);
  point.index_W = Eigen::Vector3d(c.x(), c.y(), sim::kTableTopZ + above) + Jitter(0.004);
  point.thumb_visible = false;
  point.phrase = phrase;
  demo_ = {point};
  demo_final_phrase_.clear();
  demo_stage_ = 0;
  StartDemoStage(at_s);
}

// A demonstration is reactive, as with a person: the fingers stay where they are until the
// robot acknowledges what it saw ("I see, here."), then move on to the next area; a request
// to repeat repeats the words with the fingers still in place.
void OperatorCrew::StartDemoStage(double at_s) {
  const DemoStage& st = demo_[demo_stage_];
  Act place;
  place.at_s = at_s;
  place.kind = Act::Kind::kPlaceMarkers;
  place.thumb_W = st.thumb_W;
  place.index_W = st.index_W;
  place.thumb_visible = st.thumb_visible;
  acts_.push_back(place);
  Say(st.phrase, at_s + kHoldBeforeSpeakingS);
}

void OperatorCrew::OnDemoFeedback(const io::Speech& s, double now_s) {
  if (demo_stage_ >= demo_.size()) return;
  const OperatorSpec* op = Find(current_);
  const double t = now_s + (op ? op->reaction_s : 1.0);
  if (s.about == "retry") {  // the robot did not see it: show it again
    acts_.push_back({now_s, Act::Kind::kParkMarkers});
    StartDemoStage(t);
    return;
  }
  if (demo_[demo_stage_].retract) {  // a scripted wrong area, acknowledged: take it back
    acts_.push_back({now_s + 0.3, Act::Kind::kParkMarkers});
    Say("no, not there", t);
    demo_.clear();
    demo_stage_ = 0;
    return;
  }
  ++demo_stage_;
  if (demo_stage_ < demo_.size()) {
    StartDemoStage(t);
    return;
  }
  acts_.push_back({now_s + 0.3, Act::Kind::kParkMarkers});
  if (!demo_final_phrase_.empty()) Say(demo_final_phrase_, t);
  demo_.clear();
  demo_stage_ = 0;
}

io::Heard OperatorCrew::Tick(double now_s, const sim::World& world, sim::SimState& state,
                             const std::vector<io::Speech>& robot_speech) {
  out_speech_.clear();
  out_keys_.clear();
  for (const io::Speech& s : robot_speech) OnRobotSpeech(s, now_s, world, state);
  // The script.
  if (!step_active_ && step_ < spec_.script.size()) {
    const ScriptStep& s = spec_.script[step_];
    const double ref = s.concurrent ? step_started_s_ : step_completed_s_;
    if (now_s >= ref + s.delay_s) StartStep(now_s, world, state);
  } else if (step_active_) {
    // Concurrent steps ("why", then "how", or a "stop", while the robot works) run beside the
    // active one, in order, each delay_s after the active step started; a stop is said once the
    // arm moves (TickStop).
    for (std::size_t k = step_ + 1; k < spec_.script.size() && spec_.script[k].concurrent; ++k) {
      if (concurrent_said_.count(k)) continue;
      const ScriptStep& next = spec_.script[k];
      if (now_s >= step_started_s_ + next.delay_s) {
        if (next.you_are_wrong) {
          if (TickWrongDuringGrasp(k, now_s, world, state)) concurrent_said_.insert(k);
        } else if (next.kind != ScriptStep::Kind::kStop) {
          concurrent_said_.insert(k);
          Speak(next.text, now_s, true);  // their latest words: what a request to repeat repeats
        } else if (TickStop(now_s, world, state)) {
          concurrent_said_.insert(k);
        }
      }
      break;
    }
  }
  // Scheduled acts.
  std::stable_sort(acts_.begin(), acts_.end(), [](const Act& a, const Act& b) { return a.at_s < b.at_s; });
  std::size_t done = 0;
  for (; done < acts_.size() && acts_[done].at_s <= now_s; ++done) {
    const Act& a = acts_[done];
    switch (a.kind) {
      case Act::Kind::kSay:
        Speak(a.text, now_s, a.remember);
        break;
      case Act::Kind::kType: {
        const std::size_t eq = a.text.find('=');
        out_keys_.push_back({a.text.substr(0, eq), a.text.substr(eq + 1), now_s});
        break;
      }
      case Act::Kind::kPlaceMarkers:
        if (a.thumb_visible) sim::SetMocapPose(world, state, sim::kThumbMarkerBody, a.thumb_W, Eigen::Quaterniond::Identity());
        else sim::ParkMocap(world, state, sim::kThumbMarkerBody);
        sim::SetMocapPose(world, state, sim::kIndexMarkerBody, a.index_W, Eigen::Quaterniond::Identity());
        break;
      case Act::Kind::kParkMarkers:
        sim::ParkMocap(world, state, sim::kThumbMarkerBody);
        sim::ParkMocap(world, state, sim::kIndexMarkerBody);
        break;
      case Act::Kind::kShowTag:
        ShowTag(world, state, true);
        break;
      case Act::Kind::kParkTag:
        ShowTag(world, state, false);
        break;
    }
  }
  acts_.erase(acts_.begin(), acts_.begin() + static_cast<std::ptrdiff_t>(done));
  WatchHandover(now_s, world, state);
  io::Heard heard;
  heard.speech = out_speech_;
  heard.keyboard = out_keys_;
  return heard;
}

}  // namespace irl::operators
