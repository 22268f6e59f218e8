#include "reports/html/table.h"

#include <string>

#include <gtest/gtest.h>

namespace irl::reports::html {
namespace {

TEST(Table, HeaderRowsAndNewlines) {
  Table t("grasps", {"#", "held"});
  t.Add(Row("fail").TdNum(1).TdValue(Json(false), true));
  t.Add(Row().TdNum(2).TdValue(Json(true), true));
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.Html(),
            "<table id=\"grasps\"><thead><tr><th>#</th><th>held</th></tr></thead><tbody>\n"
            "<tr class=\"fail\"><td class=\"num\">1</td><td class=\"bad\">no</td></tr>\n"
            "<tr><td class=\"num\">2</td><td class=\"good\">yes</td></tr>\n"
            "</tbody></table>");
}

TEST(Table, WhenEmptySpansEveryColumn) {
  Table t("transcript", {"time (s)", "speaker", "text"});
  t.WhenEmpty("Nobody spoke.");
  EXPECT_EQ(t.Html(),
            "<table id=\"transcript\"><thead><tr><th>time (s)</th><th>speaker</th><th>text</th></tr></thead><tbody>\n"
            "<tr><td colspan=\"3\" class=\"muted\">Nobody spoke.</td></tr>\n</tbody></table>");
  t.Add(Row().Td("robot"));
  EXPECT_EQ(t.Html().find("Nobody spoke."), std::string::npos);
}

TEST(Table, OneLineWithoutHeadAndClass) {
  Table t("", {}, "hashes ok");
  t.NoHead().OneLine().Add(Row().Th("recorded").TdHtml("<code>00ff</code>").Td("match", "match"));
  EXPECT_EQ(t.Html(),
            "<table class=\"hashes ok\"><tbody><tr><th>recorded</th><td><code>00ff</code></td>"
            "<td class=\"match\">match</td></tr></tbody></table>");
}

TEST(Row, CellsEscapeTextButNotMarkup) {
  const std::string r = Row().Td("<b>&").TdHtml("<b>x</b>").TdCode("a<b").TdSpan(2, "", "muted").Html();
  EXPECT_EQ(r,
            "<tr><td>&lt;b&gt;&amp;</td><td><b>x</b></td><td><code>a&lt;b</code></td>"
            "<td colspan=\"2\" class=\"muted\"></td></tr>");
}

TEST(ValueCell, NullNumbersBooleansAndText) {
  EXPECT_EQ(ValueCell(Json(nullptr)), "<td class=\"na\">n/a</td>");
  EXPECT_EQ(ValueCell(Json(0.25)), "<td class=\"num\">0.25</td>");
  EXPECT_EQ(ValueCell(Json(3)), "<td class=\"num\">3</td>");
  EXPECT_EQ(ValueCell(Json(true)), "<td>yes</td>");
  EXPECT_EQ(ValueCell(Json(true), false), "<td class=\"bad\">yes</td>");
  EXPECT_EQ(ValueCell(Json("a<b")), "<td>a&lt;b</td>");
  EXPECT_EQ(ValueCell(Json::array({"head", "handle"})), "<td>head, handle</td>");
}

}  // namespace
}  // namespace irl::reports::html
