#include "reports/html/replay_page.h"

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

// A frame with grasp decisions shows their pictures (after its camera images) and the page
// explains the panels once; a page without decisions has neither.
TEST(ReplayPage, DecisionPicturesAreShownAtTheirFrame) {
  ReplayPageData d;
  d.ticks = {{0, 0.0, "{}"}, {1, 0.02, "{\"decision\":[{\"index\":0}]}"}};
  const std::string jpg = "data:image/jpeg;base64,/9j/";
  d.frames = {{0, jpg, jpg, jpg, 1, 1}, {1, jpg, jpg, jpg, 2, 2}};
  EXPECT_FALSE(Has(ReplayPageHtml(d), "decision-pictures"));
  EXPECT_FALSE(Has(ReplayPageHtml(d), "decision-legend"));
  d.decision_pictures[1] = {{"decision 0: mug for human_1: act", "data:image/png;base64,iVBORw0KGgo="}};
  d.decision_pictures[5] = {{"no frame at tick 5: not shown", "data:image/png;base64,AAAA"}};
  const std::string h = ReplayPageHtml(d);
  EXPECT_EQ(Count(h, "<div class=\"decision-pictures\">"), 1);
  EXPECT_TRUE(Has(h, "id=\"decision-legend\""));
  const std::size_t frame1 = h.find("id=\"f-000001\"");
  const std::size_t picture = h.find("<img src=\"data:image/png;base64,iVBORw0KGgo=\"");
  ASSERT_NE(frame1, std::string::npos);
  ASSERT_NE(picture, std::string::npos);
  EXPECT_GT(picture, frame1);
  EXPECT_TRUE(Has(h, "<figcaption>decision 0: mug for human_1: act</figcaption>"));
  EXPECT_FALSE(Has(h, "no frame at tick 5"));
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
}  // namespace irl::reports::html
