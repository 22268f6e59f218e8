#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "sim/hash.h"
#include "sim/recording.h"
#include "sim/sim_error.h"
#include "sim/world.h"
#include "tests/support/build_paths.h"

namespace irl::sim {
namespace {

class RecordingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    WorldSpec spec;
    spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
    world_ = World::Create(spec);
    state_ = std::make_unique<SimState>(*world_);
    RecordingWriter w(*world_, "{\"scenario\": true}", "meta");
    for (int i = 0; i < 5; ++i) {
      TickRecord r = CaptureTick(*world_, *state_);
      r.wrist_hash = 1000 + i;
      r.timeline = "{\"i\":" + std::to_string(i) + "}";
      w.Append(r);
      StepTick(*world_, *state_);
    }
    bytes_ = w.Finish();
  }
  std::unique_ptr<const World> world_;
  std::unique_ptr<SimState> state_;
  std::string bytes_;
};

TEST_F(RecordingTest, RoundTrip) {
  const Recording rec = ParseRecording(bytes_, "mem.rec");
  EXPECT_EQ(rec.world_xml, world_->xml());
  EXPECT_EQ(rec.scenario_text, "{\"scenario\": true}");
  EXPECT_EQ(rec.meta, "meta");
  ASSERT_EQ(rec.ticks.size(), 5u);
  EXPECT_EQ(rec.ticks[3].tick, 3);
  EXPECT_EQ(rec.ticks[3].wrist_hash, 1003u);
  EXPECT_EQ(rec.ticks[4].timeline, "{\"i\":4}");
  EXPECT_EQ(static_cast<int>(rec.ticks[0].qpos.size()), world_->model()->nq);
}

TEST_F(RecordingTest, RestoreReproducesTheState) {
  const Recording rec = ParseRecording(bytes_, "mem.rec");
  SimState other(*world_);
  RestoreTick(*world_, other, rec.ticks[4]);
  for (int i = 0; i < world_->model()->nq; ++i) EXPECT_EQ(other.data()->qpos[i], rec.ticks[4].qpos[i]);
}

TEST_F(RecordingTest, TamperedByteIsDetected) {
  std::string bad = bytes_;
  bad[bad.size() / 2] ^= 0x01;
  EXPECT_THROW(ParseRecording(bad, "mem.rec"), SimError);
}

TEST_F(RecordingTest, TruncatedIsDetected) {
  try {
    ParseRecording(bytes_.substr(0, bytes_.size() - 20), "cut.rec");
    FAIL() << "truncated recording accepted";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.rec"), std::string::npos);
  }
}

TEST_F(RecordingTest, BadMagicIsDetected) {
  try {
    ParseRecording("{\"not\": \"a recording\"}", "x.json");
    FAIL();
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("magic"), std::string::npos);
  }
}

// A file whose checksum is right but whose end marker is not followed by exactly the checksum
// (bytes inserted after it, or the marker's tick count overlapping the checksum): rejected.
std::string WithChecksum(std::string body) {
  const std::uint64_t h = Fnv1a64(body.data(), body.size());
  body.append(reinterpret_cast<const char*>(&h), sizeof(h));
  return body;
}

TEST_F(RecordingTest, StrayBytesAfterTheEndMarkerAreRejected) {
  const std::string body = bytes_.substr(0, bytes_.size() - 8) + std::string(5, '\0');
  try {
    ParseRecording(WithChecksum(body), "stray.rec");
    FAIL() << "stray bytes accepted";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("5 stray bytes after its end marker"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace irl::sim
