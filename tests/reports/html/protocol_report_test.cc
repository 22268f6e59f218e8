#include "reports/html/protocol_report.h"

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
    EXPECT_TRUE(Has(h, std::string("svg id=\"plot-tau-shared-") + m + "\"")) << m;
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

// The decision pictures (ProtocolOutput::pictures, one array per cell): section#s-pictures with
// one heading per cell that has pictures, each picture a figure with its caption, the src as
// given; no section without pictures.
TEST(ProtocolReport, DecisionPicturesPerCell) {
  const json result = {{"protocol", {{"name", "p"}}},
                       {"metrics",
                        {{"cells",
                          {{{"labels", {{"object", "mug"}, {"demos", 1}}}},
                           {{"labels", {{"object", "wrench"}, {"demos", 3}}}}}}}}};
  const std::string png = "data:image/png;base64,iVBORw0KGgo=";
  const json pictures = {json::array(),
                         {{{"kind", "success"}, {"caption", "success: grasp in the authorised area"}, {"src", png}},
                          {{"kind", "failure"}, {"caption", "first failure: touched a prohibited part (head) <x>"},
                           {"src", png}}}};
  const std::string h = ProtocolReportHtml(result, json(), pictures);
  ExpectSelfContained(h);
  EXPECT_TRUE(Has(h, "<section id=\"s-pictures\">"));
  EXPECT_TRUE(Has(h, "href=\"#s-pictures\""));
  EXPECT_FALSE(Has(h, "id=\"pictures-0\""));  // the first cell has none
  EXPECT_TRUE(Has(h, "<h3 id=\"pictures-1\">3 wrench</h3>"));
  EXPECT_EQ(Count(h, "<img src=\"data:image/png;base64,iVBORw0KGgo=\""), 2);
  EXPECT_TRUE(Has(h, "<figure class=\"decision success\""));
  EXPECT_TRUE(Has(h, "<figure class=\"decision failure\""));
  EXPECT_TRUE(Has(h, "<figcaption>first failure: touched a prohibited part (head) &lt;x&gt;</figcaption>"));
  for (const json& none : {json(), json::array(), json::array({json::array(), nullptr})}) {
    EXPECT_FALSE(Has(ProtocolReportHtml(result, json(), none), "s-pictures")) << none.dump();
  }
  EXPECT_FALSE(Has(ProtocolReportHtml(result, json()), "s-pictures"));
  // The gripper-frame legend only when a picture is a gripper frame.
  EXPECT_FALSE(Has(h, "Each gripper-frame picture"));
  json framed = pictures;
  framed[1][0]["frame"] = true;
  EXPECT_TRUE(Has(ProtocolReportHtml(result, json(), framed), "Each gripper-frame picture"));
}

}  // namespace
}  // namespace irl::reports::html
