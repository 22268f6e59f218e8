#include "reports/html/suite_report.h"

#include <string>

#include <gtest/gtest.h>

#include "tests/reports/html/page_checks.h"

namespace irl::reports::html {
namespace {

using nlohmann::json;
using test::Count;
using test::ExpectSelfContained;
using test::Fixture;
using test::Has;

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

}  // namespace
}  // namespace irl::reports::html
