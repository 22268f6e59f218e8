// The practice poses of the trust protocol's practice variant (runner/protocols/trust_practice.h):
// on the shipped development and CI trust protocols, every cell's practice poses keep clear of
// every demonstration and evaluation pose, lie within the evaluation poses' box, come from their
// own stream (deterministic, different per cell) and differ from the evaluation stream's.
#include "runner/protocols/trust_practice.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "runner/protocols/protocol.h"
#include "sim/io/seed.h"
#include "tests/support/build_paths.h"

namespace irl::runner::protocol_detail {
namespace {

const std::string kAssets = irl::test_support::AssetsDir();
const std::string kProtocols = std::string(irl::test_support::SourceDir()) + "/scenarios/protocols/";

TEST(TrustPractice, PosesKeepClearOfEveryEvaluationPose) {
  for (const char* file : {"dev_trust.json", "ci_trust.json"}) {
    SCOPED_TRACE(file);
    const Protocol p = ReadProtocol(kProtocols + file, kAssets);
    ASSERT_TRUE(p.trust.has_value());
    const std::vector<ProtocolPose> taken = PracticeExcludedPoses(p);
    std::size_t evaluation = 0;
    for (const TrustSubset& s : p.trust->subsets) evaluation += s.poses.size();
    ASSERT_EQ(taken.size(), p.demonstration_poses.size() + evaluation);
    double x0 = 1, x1 = -1, y0 = 1, y1 = -1;
    for (const ProtocolPose& e : taken) x0 = std::min(x0, e.x), x1 = std::max(x1, e.x), y0 = std::min(y0, e.y), y1 = std::max(y1, e.y);
    std::vector<double> first_x;
    for (const ProtocolObject& o : p.objects) {
      const std::string key = AreaKey(o.train) + ".1.pu";
      const std::vector<ProtocolPose> poses = PracticePoses(PracticeSeed(p, key), 40, taken);
      ASSERT_EQ(poses.size(), 40u);
      for (const ProtocolPose& q : poses) {
        for (const ProtocolPose& e : taken) EXPECT_GE(std::hypot(q.x - e.x, q.y - e.y), kPracticeClearanceM);
        EXPECT_GE(q.x, x0);
        EXPECT_LE(q.x, x1);
        EXPECT_GE(q.y, y0);
        EXPECT_LE(q.y, y1);
        EXPECT_GE(q.yaw_deg, 0.0);
        EXPECT_LT(q.yaw_deg, 360.0);
      }
      const std::vector<ProtocolPose> again = PracticePoses(PracticeSeed(p, key), 40, taken);
      for (std::size_t k = 0; k < poses.size(); ++k) EXPECT_EQ(poses[k].x, again[k].x);
      first_x.push_back(poses[0].x);
      // Not the evaluation streams' seeds.
      for (const TrustSubset& s : p.trust->subsets)
        EXPECT_NE(PracticeSeed(p, key), io::StreamSeed(p.seed, "protocol.trust." + s.name + "." + key + ".0"));
    }
    for (std::size_t i = 1; i < first_x.size(); ++i) EXPECT_NE(first_x[i], first_x[0]) << "cells share a stream";
  }
}

TEST(TrustPractice, NoRoomThrows) {
  // A box of one point, excluded itself.
  EXPECT_THROW(PracticePoses(1, 1, {{0.0, 0.0, 0.0}}), std::runtime_error);
  EXPECT_TRUE(PracticePoses(1, 0, {{0.0, 0.0, 0.0}}).empty());
}

}  // namespace
}  // namespace irl::runner::protocol_detail
