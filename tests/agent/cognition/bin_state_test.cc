// The bin module's Q-network in the agent state (agent/cognition/bin_skill.cc, agent_state.cc):
// a robot at a bin saves its network in "bin_q_network" and an agent that loads the state
// values the bin exactly as the saved one did, whatever model file it started from; bad bytes
// are refused at "bin_q_network" and leave the agent as it was; a robot without a bin saves no
// network.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "agent/cognition/irl_agent.h"
#include "agent/memory/perceptual_memory.h"
#include "sim/io/json_path.h"
#include "tests/support/build_paths.h"

namespace irl::agent::cognition {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

IrlAgentConfig Config(const std::string& bin_model_file) {
  IrlAgentConfig c;
  c.body.urdf_path = std::string(::irl::test_support::AssetsDir()) + "/robot/ur10e.urdf";
  if (!bin_model_file.empty()) {
    c.bin = BinLayout{};
    c.bin_model_file = bin_model_file;
  }
  return c;
}

// A heightmap of the learner's grid (160 x 160 cells of 2 mm, m): two parts and the wall tops.
std::vector<float> Heap() {
  std::vector<float> h(160 * 160, 0.0f);
  for (int r = 60; r < 70; ++r)
    for (int c = 50; c < 75; ++c) h[r * 160 + c] = 0.010f;
  for (int r = 90; r < 96; ++r)
    for (int c = 88; c < 100; ++c) h[r * 160 + c] = 0.016f;
  for (int i = 0; i < 160; ++i)
    for (int w = 0; w < 5; ++w) h[w * 160 + i] = h[(159 - w) * 160 + i] = h[i * 160 + w] = h[i * 160 + 159 - w] = 0.05f;
  return h;
}

class BinState : public ::testing::Test {
 protected:
  void SetUp() override {
    // Another network than the shipped one: a fresh learner of its own seed, as a model file.
    other_file_ = (fs::temp_directory_path() / ("bin_state_test_" + std::to_string(::getpid()) + ".pt")).string();
    learning::BinQOptions o;
    o.seed = 5;
    o.use_pretrained = false;
    std::ofstream(other_file_, std::ios::binary) << learning::BinQLearner(o).SaveBytes();
  }
  void TearDown() override { std::remove(other_file_.c_str()); }
  std::string shipped_ = std::string(::irl::test_support::AssetsDir()) + "/agent/bin_q_small.pt";
  std::string other_file_;
};

TEST_F(BinState, ASavedAndReloadedAgentGivesIdenticalQMaps) {
  const IrlAgent saved(Config(shipped_));
  IrlAgent loaded(Config(other_file_));
  ASSERT_NE(saved.bin_learner(), nullptr);
  ASSERT_NE(loaded.bin_learner(), nullptr);
  const auto maps = saved.bin_learner()->QMaps(Heap());
  ASSERT_NE(loaded.bin_learner()->QMaps(Heap()), maps) << "the two model files should differ";
  const json state = saved.SaveState();
  ASSERT_TRUE(state.contains("bin_q_network"));
  loaded.LoadState(state);
  EXPECT_EQ(loaded.bin_learner()->QMaps(Heap()), maps);
  EXPECT_EQ(loaded.bin_learner()->moves(), saved.bin_learner()->moves());
  EXPECT_EQ(loaded.bin_learner()->updates(), saved.bin_learner()->updates());
  EXPECT_EQ(loaded.SaveState().dump(), state.dump());
  // Through text, as irlbench run writes and --agent-state reads it.
  IrlAgent again(Config(other_file_));
  again.LoadState(json::parse(state.dump(2)));
  EXPECT_EQ(again.bin_learner()->QMaps(Heap()), maps);
}

TEST_F(BinState, BadBytesAreRefusedAtTheirKeyAndLeaveTheAgentAsItWas) {
  IrlAgent agent(Config(other_file_));
  const json good = agent.SaveState();
  const auto before = agent.bin_learner()->QMaps(Heap());
  const json shipped = IrlAgent(Config(shipped_)).SaveState();
  for (const json& bad : {json("not base64 !"), json(memory::Base64Encode("not an archive")), json(42)}) {
    json s = shipped;
    s["bin_q_network"] = bad;
    try {
      agent.LoadState(s);
      ADD_FAILURE() << "accepted bin_q_network " << bad.dump().substr(0, 40);
    } catch (const io::JsonInputError& e) {
      EXPECT_EQ(e.path(), "bin_q_network") << e.what();
    }
    EXPECT_EQ(agent.bin_learner()->QMaps(Heap()), before);
    EXPECT_EQ(agent.SaveState(), good);
  }
}

TEST_F(BinState, ARobotWithoutABinSavesNoNetworkAndKeepsOneItLoads) {
  IrlAgent table(Config(""));
  EXPECT_EQ(table.bin_learner(), nullptr);
  EXPECT_FALSE(table.SaveState().contains("bin_q_network"));
  // A bin robot's state loads into it, network included, and saves back the same.
  const json state = IrlAgent(Config(shipped_)).SaveState();
  table.LoadState(state);
  ASSERT_NE(table.bin_learner(), nullptr);
  EXPECT_EQ(table.SaveState()["bin_q_network"], state["bin_q_network"]);
}

}  // namespace
}  // namespace irl::agent::cognition
