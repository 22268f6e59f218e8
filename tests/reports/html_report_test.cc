#include "reports/html_report.h"

#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "reports/replay_html.h"
#include "reports/trust_metrics.h"
#include "tests/support/build_paths.h"

namespace irl::reports {
namespace {

using nlohmann::json;

json Fixture(const std::string& name) {
  std::ifstream in(std::string(irl::test_support::TestDataDir()) + "/reports/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return json::parse(ss.str());
}

bool Has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

int Count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

// Self-contained: no script, no external resource (the SVG namespace URI is not a fetch).
void ExpectSelfContained(const std::string& html) {
  EXPECT_FALSE(Has(html, "<script")) << "report pages need no script";
  EXPECT_FALSE(Has(html, "src=\"http"));
  EXPECT_FALSE(Has(html, "href=\"http"));
  EXPECT_FALSE(Has(html, "<link"));
  EXPECT_FALSE(Has(html, "@import"));
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_TRUE(Has(html, "</html>"));
}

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

// An interaction episode with act-or-ask decisions (runner/decision_log.h): the per-block table,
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

// A trust protocol's page (fixture: a real ci_trust run, 2 decisions per subset): the
// table-A.2-style table with the thesis rows and the extra ms from timing.json, the subsets, the
// S-FPR curve, every method's ROC on one plot, tau histograms (good vs wrong) and reliability.
TEST(ProtocolReport, TrustProtocolHasTableA2AndThePlots) {
  const json r = Fixture("protocol_trust_fixture.json");
  const json timing = {{"wall_s", 12.5},
                       {"cells", json::array()},
                       {"trust",
                        {{"extra_inference_ms_per_decision",
                          {{"map_value", 0.001}, {"trustnet", 2.5}, {"trustnet_weighted_ensemble", 4.75},
                           {"mc_dropout", 19.0}, {"ensemble", 9.5}}}}}};
  const std::string h = ProtocolReportHtml(r, timing);
  ExpectSelfContained(h);
  for (const char* id : {"section id=\"s-trust-protocol\"", "table id=\"trust-table\"", "table id=\"trust-subsets\"",
                         "svg id=\"plot-sfpr\"", "svg id=\"plot-roc\"", "table id=\"trust\"",
                         "table id=\"trust-decisions\"", "href=\"#s-trust-protocol\""}) {
    EXPECT_TRUE(Has(h, id)) << id;
  }
  for (const char* m : {"map-value", "trustnet", "trustnet-weighted-ensemble", "mc-dropout", "ensemble"}) {
    EXPECT_TRUE(Has(h, std::string("svg id=\"plot-tau-") + m + "\"")) << m;
    EXPECT_TRUE(Has(h, std::string("svg id=\"plot-reliability-") + m + "\"")) << m;
  }
  EXPECT_TRUE(Has(h, "<em>thesis: TrustNet, Cornell</em>"));
  EXPECT_TRUE(Has(h, "<td class=\"num\">80.0 %</td>"));  // the thesis's TrustNet AUROC
  EXPECT_TRUE(Has(h, "<td class=\"num\">19</td>"));      // mc_dropout's extra ms from timing.json
  EXPECT_TRUE(Has(h, "GS-15%-FPR"));
  // One ROC curve and one S-FPR line per method with both classes; one decision row each.
  EXPECT_EQ(Count(h, "<tr class=\"head\"><td>"), 5 + 8);  // table A.2 rows + the headline metrics
  EXPECT_EQ(Count(h, "<tr class=\"fail\"><td class=\"num\">0</td>"),
            static_cast<int>(r["trust_protocol"]["subsets"][0]["wrong"].get<int>() +
                             r["trust_protocol"]["subsets"][1]["wrong"].get<int>() +
                             r["trust_protocol"]["subsets"][2]["wrong"].get<int>() +
                             r["trust_protocol"]["subsets"][3]["wrong"].get<int>()));
  EXPECT_EQ(h, ProtocolReportHtml(r, timing));  // deterministic
  // A grasping-table protocol has no trust section.
  json plain = r;
  plain.erase("trust_protocol");
  plain["metrics"].erase("trust");
  EXPECT_FALSE(Has(ProtocolReportHtml(plain, timing), "s-trust-protocol"));
  EXPECT_NO_THROW(ProtocolReportHtml(json{{"trust_protocol", {{"table", 3}, {"subsets", "x"}, {"decisions", {1}}}}},
                                     json()));
}

TEST(SuiteReport, EntriesTotalsFailedThresholdsAndLinks) {
  const json suite = Fixture("suite_result_fixture.json");
  const json failed = Fixture("episode_failed_fixture.json");
  const std::string h = SuiteReportHtml(
      suite, {{"pick_cup_<handle>", failed}}, [](const std::string& n) { return "episodes/" + n + "/report.html"; },
      [](const std::string& n) { return "episodes/" + n + "/replay.html"; });
  ExpectSelfContained(h);
  for (const char* id : {"table id=\"totals\"", "table id=\"entries\"", "table id=\"failed-thresholds\"",
                         "svg id=\"plot-thresholds\"", "svg id=\"plot-grasp-rate\"",
                         "id=\"outcome\" class=\"badge failed\""}) {
    EXPECT_TRUE(Has(h, id)) << id;
  }
  EXPECT_TRUE(Has(h, "href=\"episodes/pick_cup_&lt;handle&gt;/report.html\""));
  EXPECT_TRUE(Has(h, "href=\"episodes/pick_cup_&lt;handle&gt;/replay.html\">replay</a>"));
  EXPECT_FALSE(Has(h, "episodes/pick_by_part/replay.html"));  // passed: no replay link
  EXPECT_TRUE(Has(h, "unknown model &quot;hammer&quot;"));
  EXPECT_TRUE(Has(h, "class=\"badge error\">ERROR"));
  EXPECT_EQ(Count(h, "<tr class=\"fail\"><td>pick_cup_&lt;handle&gt;</td>"), 2);  // failed thresholds
  EXPECT_TRUE(Has(h, "pad contact on prohibited part"));  // the failure detail of the episode
}

TEST(SuiteReport, OutcomeFromTotals) {
  json suite = Fixture("suite_result_fixture.json");
  suite["totals"]["failed"] = 0;
  suite["totals"]["errored"] = 0;
  EXPECT_TRUE(Has(SuiteReportHtml(suite, {}, nullptr), "id=\"outcome\" class=\"badge passed\""));
  suite["totals"]["errored"] = 1;
  EXPECT_TRUE(Has(SuiteReportHtml(suite, {}, nullptr), "id=\"outcome\" class=\"badge error\""));
  EXPECT_NO_THROW(SuiteReportHtml(json::object(), {}, nullptr));
}

TEST(TimelineEvents, DescribesEachKindOfEntry) {
  EXPECT_TRUE(DescribeTimelineEntry(json::object()).empty());
  EXPECT_EQ(DescribeTimelineEntryLine("{}"), "");
  const json e = {{"phase", "grasp:lift"},
                  {"heard", {{{"speaker", "operator:op"}, {"text", "pick it"}, {"confidence", 0.9}}}},
                  {"said", {{{"speaker", "robot"}, {"text", "OK"}}}},
                  {"grasp", {{"object", "cup_1"}, {"target_part", "handle"}, {"held", true},
                             {"in_authorised_area", false}, {"prohibited_contact", true},
                             {"parts_touched", {"body", "handle"}}}},
                  {"failure", {{"reason", "physics_diverged"}, {"detail", "bad qvel"}}},
                  {"question", {{"type", "missing_affordance"}}}};
  const auto d = DescribeTimelineEntry(e);
  ASSERT_EQ(d.size(), 6u);
  EXPECT_EQ(d[0], "FAILURE physics_diverged: bad qvel");
  EXPECT_EQ(d[1], "agent heard operator:op (confidence 0.9): \"pick it\"");
  EXPECT_EQ(d[2], "grasp of cup_1 (target handle): held, NOT in authorised area, PROHIBITED contact; touched [body, handle]");
  EXPECT_EQ(d[3], "robot said: \"OK\"");
  EXPECT_EQ(d[4], "phase -> grasp:lift");
  EXPECT_EQ(d[5], "question: {\"type\":\"missing_affordance\"}");
  EXPECT_EQ(DescribeTimelineEntryLine("not json"), "unparsed: \"not json\"");
}

TEST(ReplayPage, FramesEventsAndMismatchesAreShown) {
  ReplayPageData d;
  d.title = "smoke <1>";
  d.recording_path = "episode.rec";
  d.report_href = "report.html";
  d.ticks_in_recording = 4;
  d.ticks_checked = 4;
  d.mismatched_ticks = {2};
  d.ticks = {{0, 0.0, "{\"phase\":\"observe\"}"}, {1, 0.02, "{\"said\":[{\"speaker\":\"robot\",\"text\":\"hi\"}]}"},
             {2, 0.04, "{}"}, {3, 0.06, "{\"phase\":\"done\"}"}};
  const std::string jpg = "data:image/jpeg;base64,/9j/";
  d.frames = {{0, jpg + "w0", jpg + "d0", jpg + "s0", 0x0123456789abcdefULL, 0x0123456789abcdefULL},
              {2, jpg + "w2", jpg + "d2", jpg + "s2", 0x1111ULL, 0x2222ULL},
              {3, jpg + "w3", "", jpg + "s3", 0, 0x3333ULL}};
  d.image_width = 320;
  d.image_height = 180;
  const std::string h = ReplayPageHtml(d);
  EXPECT_TRUE(Has(h, "id=\"hash-check\" class=\"mismatch\""));
  EXPECT_TRUE(Has(h, "at 1 of 4 ticks (2)"));
  EXPECT_EQ(Count(h, "<section class=\"frame"), 3);
  EXPECT_TRUE(Has(h, "<section class=\"frame mismatch\" id=\"f-000002\""));
  EXPECT_TRUE(Has(h, "wrist hash MISMATCH"));
  EXPECT_TRUE(Has(h, "no recorded wrist hash"));
  // Tick 1 has no frame: its entry is shown at the next frame, and listed (without a link).
  EXPECT_TRUE(Has(h, "Since the previous frame:"));
  EXPECT_TRUE(Has(h, "<tr><td class=\"num\">1</td>"));
  EXPECT_TRUE(Has(h, "<a href=\"#f-000003\">3</a>"));
  EXPECT_TRUE(Has(h, "table id=\"events\""));
  EXPECT_TRUE(Has(h, "svg xmlns=\"http://www.w3.org/2000/svg\" id=\"phase-strip\""));
  EXPECT_TRUE(Has(h, "input id=\"slider\""));
  EXPECT_TRUE(Has(h, "smoke &lt;1&gt;"));
  EXPECT_EQ(Count(h, "<img src=\"data:image/jpeg;base64,"), 8);
  EXPECT_EQ(Count(h, "width=\"320\" height=\"180\""), 8);
  EXPECT_FALSE(Has(h, "src=\"http"));
  // Each frame lists its recorded and re-rendered wrist hash and whether they match.
  EXPECT_EQ(Count(h, "<table class=\"hashes"), 3);
  EXPECT_TRUE(Has(h, "<table class=\"hashes ok\"><tbody><tr><th>wrist hash recorded</th><td><code>0123456789abcdef</code>"
                     "</td><th>re-rendered</th><td><code>0123456789abcdef</code></td><td class=\"match\">match</td>"));
  EXPECT_TRUE(Has(h, "<table class=\"hashes mismatch\"><tbody><tr><th>wrist hash recorded</th><td><code>0000000000001111"
                     "</code></td><th>re-rendered</th><td><code>0000000000002222</code></td><td class=\"match\">MISMATCH</td>"));
  EXPECT_TRUE(Has(h, "<table class=\"hashes none\"><tbody><tr><th>wrist hash recorded</th><td><code>-</code>"));
  d.mismatched_ticks.clear();
  EXPECT_TRUE(Has(ReplayPageHtml(d), "id=\"hash-check\" class=\"ok\""));
}

TEST(ReplayPage, DataUriIsBase64AndHashesAreHex) {
  EXPECT_EQ(DataUri("image/png", ""), "data:image/png;base64,");
  EXPECT_EQ(DataUri("image/jpeg", "f"), "data:image/jpeg;base64,Zg==");
  EXPECT_EQ(DataUri("image/jpeg", "fo"), "data:image/jpeg;base64,Zm8=");
  EXPECT_EQ(DataUri("image/jpeg", "foo"), "data:image/jpeg;base64,Zm9v");
  EXPECT_EQ(DataUri("image/jpeg", "foobar"), "data:image/jpeg;base64,Zm9vYmFy");
  EXPECT_EQ(DataUri("a/b", std::string("\xff\xfe\x00", 3)), "data:a/b;base64,//4A");
  EXPECT_EQ(HashHex(0), "0000000000000000");
  EXPECT_EQ(HashHex(0xcbf29ce484222325ULL), "cbf29ce484222325");
}

}  // namespace
}  // namespace irl::reports
