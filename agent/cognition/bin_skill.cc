// IrlAgent's bin-picking skill binpick (thesis 4.2, after Zeng et al.'s VPG): the leaves
// BinEmpty and ClearBin of its tree (skill_library.h, BinpickTemplate). ClearBin runs the
// agent's BinClearer (agent/motion/bin_clearer.h) with the Q-network loaded from the bin
// module's model file, greedily and without learning: observe the bin from the observation
// pose (its own wrist depth frame -> heightmap), push or grasp at the highest of the 16 Q-maps,
// carry a part it senses held to the drop zone, and again, until its own heightmap shows no
// proto-object (success) or it has made bin_max_moves moves (failure). While it runs, the
// clearer commands the arm and asks for the wrist frames (IrlAgent::Tick, NextLook).
//
// The Q-network is part of the agent state (agent_state.cc): "bin_q_network" holds its
// BinQLearner::SaveBytes (online and target networks, move and update counters) in Base64; a
// state that has it replaces the model file's network, so a saved-and-reloaded agent values the
// bin as the saved one did.
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "agent/cognition/irl_agent.h"
#include "agent/learning/bin_q_learner.h"
#include "agent/memory/json_check.h"
#include "agent/memory/perceptual_memory.h"
#include "agent/motion/bin_clearer.h"

namespace irl::agent::cognition {
using nlohmann::json;

void IrlAgent::InstallBinModule() {
  if (!config_.bin) return;
  std::ifstream in(config_.bin_model_file, std::ios::binary);
  if (!in) throw std::runtime_error("IrlAgentConfig::bin_model_file: cannot read '" + config_.bin_model_file + "'");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  bin_learner_ = std::make_unique<learning::BinQLearner>(BinLearnerOptions());
  bin_learner_->LoadBytes(bytes.str(), config_.bin_model_file);
  procedural_.Add({"binpick", {"?loc"}, true, {}, BinpickTemplate(), "prior"});
  semantic_.AddConcept(memory::ConceptKind::kSkill, "binpick", {"binpick"}, "prior");
  semantic_.AddConcept(memory::ConceptKind::kLocation, "bin", {"bin"}, "prior");
  working_.AddEntity(memory::EntityKind::kLocation, "bin");
}

learning::BinQOptions IrlAgent::BinLearnerOptions() const {
  learning::BinQOptions o;
  o.use_pretrained = false;  // the saved networks replace the initial weights
  if (config_.bin) o.bin_inner_half_size_m = config_.bin->inner_half_size_m;
  return o;
}

std::string IrlAgent::SaveBinState() const { return memory::Base64Encode(bin_learner_->SaveBytes()); }

std::unique_ptr<learning::BinQLearner> IrlAgent::LoadBinState(const json& state) const {
  namespace jc = memory::json_check;
  if (!state.contains("bin_q_network")) return nullptr;
  const std::string text = jc::String(state, "bin_q_network", "");
  std::string bytes;
  try {
    bytes = memory::Base64Decode(text);
  } catch (const std::exception& e) {
    jc::Fail("bin_q_network", std::string("not Base64: ") + e.what());
  }
  auto learner = std::make_unique<learning::BinQLearner>(BinLearnerOptions());
  try {
    learner->LoadBytes(bytes, "the bin Q-network");
  } catch (const std::exception& e) {
    jc::Fail("bin_q_network", e.what());
  }
  return learner;
}

bool IrlAgent::BinEmpty(const std::string& location) { return location == "bin" && bin_seen_empty_; }

void IrlAgent::TraceBinMoves(bool all) {
  if (!bin_clearer_) return;
  const auto& moves = bin_clearer_->moves();
  // A move's record is complete once the heightmap after it was taken: the next move started,
  // or the clearer stopped.
  const std::size_t complete = all ? moves.size() : (moves.empty() ? 0 : moves.size() - 1);
  for (; bin_moves_traced_ < complete; ++bin_moves_traced_) {
    const BinMove& m = moves[bin_moves_traced_];
    Trace({{"bin_move", bin_moves_traced_},
           {"primitive", m.action.primitive == learning::BinPrimitive::kPush ? "push" : "grasp"},
           {"rotation", m.action.rotation},
           {"cell", {m.action.row, m.action.col}},
           {"q", m.action.q},
           {"outcome", m.outcome},
           {"bin_looked_empty", m.terminal}});
  }
}

bt::Status IrlAgent::ClearBin(const std::string& location, double now_s, bool first) {
  if (first) {
    if (!config_.bin || !bin_learner_ || location != "bin") {
      Trace({{"bin", "no bin to clear"}, {"location", location}});
      return bt::Status::kFailure;
    }
    BinClearerOptions o;
    o.max_moves = config_.bin_max_moves;
    o.learn = false;
    o.explore = false;
    bin_clearer_ = std::make_unique<BinClearer>(*model_, q_observation_, *config_.bin, *bin_learner_, o);
    bin_clearer_->Start(last_obs_);
    bin_moves_traced_ = 0;
    bin_seen_empty_ = false;
    last_motion_ = "bin_clearing";  // not at the observation pose for the scene model
    scene_fresh_ = false;
    Trace({{"bin", "clearing"}, {"max_moves", config_.bin_max_moves}, {"time_s", now_s}});
    return bt::Status::kRunning;
  }
  if (!bin_clearer_) return bt::Status::kFailure;
  if (!bin_clearer_->Done()) {
    TraceBinMoves(false);
    return bt::Status::kRunning;
  }
  TraceBinMoves(true);
  bin_seen_empty_ = bin_clearer_->SawEmpty();
  const int moves = bin_clearer_->moves_started();
  Trace({{"bin", bin_seen_empty_ ? "looks empty" : "move budget reached"}, {"moves", moves}});
  bin_clearer_.reset();
  motor_->Hold(last_obs_);  // the clearer ended at the observation pose, after its last look
  last_motion_ = "to_observation";
  return bin_seen_empty_ ? bt::Status::kSuccess : bt::Status::kFailure;
}

void IrlAgent::HaltBinClearing() {
  if (!bin_clearer_) return;
  TraceBinMoves(true);
  bin_clearer_.reset();
  motor_->Hold(last_obs_);
  last_motion_ = "bin_halted";
}

}  // namespace irl::agent::cognition
