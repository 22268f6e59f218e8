#include "reports/html/episode_report.h"

#include <string>

#include <gtest/gtest.h>

#include "reports/trust_metrics.h"
#include "tests/reports/html/page_checks.h"

namespace irl::reports::html {
namespace {

using nlohmann::json;
using test::Count;
using test::ExpectSelfContained;
using test::Fixture;
using test::Has;

TEST(EpisodeReport, FailedEpisodeShowsWhyTablesPlotsAndTheReplayLink) {
  const std::string h = EpisodeReportHtml(Fixture("episode_failed_fixture.json"), "replay.html");
  ExpectSelfContained(h);
  for (const char* id : {"table id=\"thresholds\"", "table id=\"metrics\"", "table id=\"questions\"",
                         "table id=\"grasps\"", "table id=\"transcript\"", "table id=\"episode\"",
                         "table id=\"cells\"", "table id=\"trust\"", "svg id=\"plot-grasps\"",
                         "svg id=\"plot-questions\"", "svg id=\"plot-cells\"", "svg id=\"plot-roc\"",
                         "svg id=\"plot-tau-trustnet\"", "svg id=\"plot-reliability-trustnet\"",
                         "id=\"failure\"", "id=\"outcome\" class=\"badge failed\""}) {
    EXPECT_TRUE(Has(h, id)) << id;
  }
  EXPECT_TRUE(Has(h, "<a id=\"replay-link\" href=\"replay.html\">"));
  EXPECT_TRUE(Has(h, "threshold_failed</strong> at control tick <a href=\"replay.html#f-000710\">710</a>"));
  // Each grasp links to its frame on the replay page (time / control period = tick).
  EXPECT_TRUE(Has(h, "<a href=\"replay.html#f-000494\">frame</a>"));
  EXPECT_TRUE(Has(h, "<a href=\"replay.html#f-000710\">frame</a>"));
  // Text is escaped, never interpreted.
  EXPECT_TRUE(Has(h, "&lt;b&gt;escaped&lt;/b&gt;"));
  EXPECT_FALSE(Has(h, "<b>escaped</b>"));
  EXPECT_TRUE(Has(h, "pick_by_part_&lt;fixture&gt;"));
  EXPECT_TRUE(Has(h, "Where should I grasp the cup? &lt;&amp;&gt;"));
  // Grasp rows: three attempts, two not in the authorised area; prohibited contact flagged.
  EXPECT_EQ(Count(h, "<tr class=\"fail\"><td class=\"num\">"), 2);
  EXPECT_TRUE(Has(h, "<td class=\"bad\">yes</td>"));  // prohibited contact = yes is bad
  // Questions by type vs oracle.
  EXPECT_TRUE(Has(h, "<td>missing_affordance</td><td class=\"num\">2</td><td class=\"num\">1</td>"));
  // Boolean thresholds read as booleans.
  EXPECT_TRUE(Has(h, "<td>= true</td>"));
  EXPECT_EQ(h, EpisodeReportHtml(Fixture("episode_failed_fixture.json"), "replay.html"));
}

TEST(EpisodeReport, PassedEpisodeWithoutReplayHasNoFailureBoxNorLink) {
  json r = Fixture("episode_failed_fixture.json");
  r["outcome"] = "passed";
  r.erase("failure");
  r.erase("trust");
  r.erase("cells");
  const std::string h = EpisodeReportHtml(r, "");
  ExpectSelfContained(h);
  EXPECT_FALSE(Has(h, "id=\"failure\""));
  EXPECT_FALSE(Has(h, "replay-link"));
  EXPECT_FALSE(Has(h, "plot-roc"));
  EXPECT_FALSE(Has(h, "table id=\"cells\""));
  EXPECT_TRUE(Has(h, "class=\"badge passed\""));
}

TEST(EpisodeReport, GraspLessonsShowWhatWasTrainedAndWhatReused) {
  json r = Fixture("episode_failed_fixture.json");
  r["requests"] = json::array();
  r["metrics"]["trainings"] = 1;
  r["metrics"]["trainings_saved"] = 1;
  r["lessons"] = json::parse(R"([
    {"time_s": 10.72, "operator": "h1", "human": "human_1", "object": "wrench", "trained": true, "reused_from": null},
    {"time_s": 59.94, "operator": "h3", "human": "human_3", "object": "wrench", "trained": false, "reused_from": "human_1"}])");
  const std::string h = EpisodeReportHtml(r, "");
  ExpectSelfContained(h);
  EXPECT_TRUE(Has(h, "<h3>Grasp lessons: 1 trained, 1 reused</h3>"));
  EXPECT_TRUE(Has(h, "table id=\"lessons\""));
  EXPECT_EQ(Count(h, "<td>trained</td>"), 1);
  EXPECT_EQ(Count(h, "<td>reused from human_1</td>"), 1);
  EXPECT_TRUE(Has(h, "<code>trainings_saved</code>")) << "in the metrics table too";
  r.erase("lessons");
  EXPECT_FALSE(Has(EpisodeReportHtml(r, ""), "table id=\"lessons\"")) << "nothing without lessons";
}

TEST(EpisodeReport, TrustAndCellsInsideMetricsAreFoundToo) {
  json r = Fixture("episode_failed_fixture.json");
  r["metrics"]["trust"] = r["trust"];
  r["metrics"]["cells"] = r["cells"];
  r.erase("trust");
  r.erase("cells");
  const std::string h = EpisodeReportHtml(r, "");
  EXPECT_TRUE(Has(h, "svg id=\"plot-roc\""));
  EXPECT_TRUE(Has(h, "svg id=\"plot-cells\""));
}

// What `irlbench metrics` (TrustMetricsJson) emits is what the report plots: ROC, tau histogram
// and reliability per method, and the contingency table at t as columns.
TEST(EpisodeReport, DrawsTheTrustMetricsLibraryOutput) {
  const std::vector<double> tau = {.05, .15, .35, .45, .55, .65, .85, .95};
  const std::vector<int> wrong = {0, 0, 1, 0, 0, 1, 0, 1};
  std::vector<TrustDecision> d;
  for (std::size_t i = 0; i < tau.size(); ++i) d.push_back({tau[i], wrong[i] != 0});
  TrustMetricsOptions o;
  o.bins = 4;
  json r = Fixture("episode_failed_fixture.json");
  r.erase("trust");
  r["metrics"]["trust"] = {{"TrustNet", TrustMetricsJson(ComputeTrustMetrics(d, o))},
                           {"one class", TrustMetricsJson(ComputeTrustMetrics({{.2, false}, {.4, false}}, o))}};
  const std::string h = EpisodeReportHtml(r, "");
  ExpectSelfContained(h);
  for (const char* id : {"table id=\"trust\"", "svg id=\"plot-roc\"", "svg id=\"plot-tau-trustnet\"",
                         "svg id=\"plot-reliability-trustnet\"", "svg id=\"plot-tau-one-class\"",
                         "<th><code>at_threshold.npv</code></th>", "<th><code>gs_at_beta_fpr</code></th>",
                         "TrustNet (AUROC 0.733)"}) {
    EXPECT_TRUE(Has(h, id)) << id;
  }
  // The one-class method has no ROC: one curve only, and its undefined metrics read n/a.
  EXPECT_FALSE(Has(h, "one class (AUROC"));
  EXPECT_TRUE(Has(h, "<td class=\"na\">n/a</td>"));
  EXPECT_EQ(Count(h, "<tr><td>TrustNet</td>"), 1);
}

// An interaction episode with act-or-ask decisions (runner/episode/decision_log.h): the per-block table,
// its curves and every decision; a block with a missed alarm is marked.
TEST(EpisodeReport, ActiveLearningDecisionsPerBlock) {
  json r = Fixture("episode_failed_fixture.json");
  const auto block = [](int k, int fn, int questions) {
    return json{{"block", k}, {"first_decision", 3 * k}, {"last_decision", 3 * k + 2}, {"decisions", 3},
                {"questions", questions}, {"asked", 2 - fn}, {"tp", 0}, {"fp", 2 - fn}, {"tn", 1}, {"fn", fn},
                {"npv", fn ? 0.5 : 1.0}, {"acc", 0.333}, {"threshold_min", 0.1}, {"threshold_max", 0.3}};
  };
  r["trust_decisions"] = {{"method", "trustnet"}, {"block", 3}, {"counterfactual", true},
                          {"as_decided", {{"decisions", 6}, {"asked", 3}, {"tp", 0}, {"fp", 3}, {"tn", 2}, {"fn", 1}}},
                          {"blocks", {block(0, 1, 8), block(1, 0, 1)}}};
  r["decisions"] = {{{"index", 0}, {"time_s", 26.1}, {"case", "pose"}, {"object_id", "wrench_1"}, {"tau", 0.52},
                     {"threshold", 0.1}, {"asked", true}, {"wrong", true},
                     {"counterfactual", {{"parts_touched", {"head", "handle"}}}}, {"executed_right", nullptr}}};
  const std::string h = EpisodeReportHtml(r, "");
  ExpectSelfContained(h);
  for (const char* id : {"table id=\"decision-blocks\"", "svg id=\"plot-blocks\"", "table id=\"decisions\"",
                         "<code>trustnet</code>", "head, handle", "0.1&ndash;0.3"}) {
    EXPECT_TRUE(Has(h, id)) << id;
  }
  EXPECT_EQ(Count(h, "<tr class=\"fail\"><td class=\"num\">0</td><td>0&ndash;2</td>"), 1) << "the block with a missed alarm";
  json no_blocks = Fixture("episode_failed_fixture.json");
  EXPECT_FALSE(Has(EpisodeReportHtml(no_blocks, ""), "decision-blocks"));
}

TEST(EpisodeReport, MalformedResultsDoNotThrow) {
  for (const json& r : {json(nullptr), json::array({1, 2}), json("text"), json::object(),
                        json{{"metrics", "oops"}, {"grasps", 3}, {"thresholds", {{{"metric", 1}}}},
                             {"transcript", {1, "a"}}, {"trust", {{"m", {{"roc", "bad"}}}}}}}) {
    std::string h;
    EXPECT_NO_THROW(h = EpisodeReportHtml(r, "")) << r.dump();
    EXPECT_TRUE(Has(h, "table id=\"thresholds\"")) << r.dump();
    EXPECT_TRUE(Has(h, "n/a"));
  }
}

}  // namespace
}  // namespace irl::reports::html
