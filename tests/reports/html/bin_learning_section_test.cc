// The bin-picking learning curves of a protocol page (reports/html/bin_learning_section.h): both
// plots with our curves, the greedy test's marker and the thesis's and VPG's figures beside
// them; nothing for a protocol without bin picking.
#include "reports/html/bin_learning_section.h"

#include <string>

#include <gtest/gtest.h>

#include "reports/html/protocol_report.h"
#include "tests/reports/html/page_checks.h"

namespace irl::reports::html {
namespace {

using nlohmann::json;
using test::Count;
using test::Has;

json BinMetrics() {
  const json marks = json::array(
      {{{"source", "thesis 4.2"}, {"metric", "completion_rate"}, {"rate", 0.82}, {"moves", 2000}, {"text", "thesis 82% at 2000"}},
       {{"source", "VPG"}, {"metric", "completion_rate"}, {"rate", 0.827}, {"moves", nullptr}, {"text", "VPG 82.7%"}},
       {{"source", "VPG"}, {"metric", "push_then_grasp_rate"}, {"rate", 0.609}, {"moves", nullptr}, {"text", "VPG 60.9%"}}});
  const json curve = {{"seed", 0},
                      {"train_moves", 300},
                      {"test_completion_rate", 0.5},
                      {"smoothed",
                       {{"window_moves", 200},
                        {"completion", {{20, 0.0}, {45, 0.5}, {300, 0.25}}},
                        {"grasp_success", {{20, 0.1}, {45, 0.2}, {300, 0.3}}},
                        {"push_then_grasp", {{20, nullptr}, {45, 0.5}, {300, 0.4}}}}}};
  return {{"bin_picking",
           {{"dispersion", {{"learning_curves", {curve}}, {"reference_marks", marks}}},
            {"image_change", {{"learning_curves", {curve}}, {"reference_marks", marks}}}}}};
}

TEST(BinLearningSection, PlotsOursBesideTheThesisAndVpg) {
  const std::string h = BinLearningSection(BinMetrics());
  for (const char* id : {"section id=\"s-bin-learning\"", "svg id=\"plot-bin-completion\"", "svg id=\"plot-bin-grasp\""})
    EXPECT_TRUE(Has(h, id)) << id;
  for (const char* legend : {"dispersion seed 0", "image_change seed 0: greedy test", "dispersion seed 0: push then grasp",
                             "thesis 82% at 2000", "VPG 82.7%", "VPG 60.9%"})
    EXPECT_TRUE(Has(h, legend)) << legend;
  // The thesis's figure on the completion plot only, VPG's push-then-grasp on the other only.
  const std::size_t split = h.find("svg id=\"plot-bin-grasp\"");
  ASSERT_NE(split, std::string::npos);
  const std::string completion = h.substr(0, split), grasp = h.substr(split);
  EXPECT_TRUE(Has(completion, "thesis 82% at 2000"));
  EXPECT_FALSE(Has(grasp, "thesis 82% at 2000"));
  EXPECT_TRUE(Has(grasp, "VPG 60.9%"));
  EXPECT_FALSE(Has(completion, "VPG 60.9%"));
  EXPECT_GT(Count(completion, "VPG 82.7%"), 0);
  EXPECT_TRUE(Has(h, "last 200 moves"));
  EXPECT_EQ(h, BinLearningSection(BinMetrics()));  // deterministic
  EXPECT_TRUE(Has(ProtocolReportHtml({{"metrics", BinMetrics()}}, json()), "svg id=\"plot-bin-completion\""));
  EXPECT_EQ(BinLearningSection(json{{"cells", json::array()}}), "");
  EXPECT_NO_THROW(BinLearningSection(json{{"bin_picking", {{"dispersion", {{"learning_curves", {1, "x"}}}}}}}));
}

}  // namespace
}  // namespace irl::reports::html
