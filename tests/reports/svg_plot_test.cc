#include "reports/svg_plot.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace irl::reports::svg {
namespace {

int Count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

// Every '&' starts an entity, the root element is closed once, and tags balance.
void ExpectWellFormedSvg(const std::string& s) {
  EXPECT_EQ(s.rfind("<svg ", 0), 0u) << s.substr(0, 80);
  EXPECT_EQ(Count(s, "<svg"), 1);
  EXPECT_EQ(Count(s, "</svg>"), 1);
  EXPECT_EQ(s.substr(s.size() - 6), "</svg>");
  for (std::size_t p = s.find('&'); p != std::string::npos; p = s.find('&', p + 1)) {
    const std::string rest = s.substr(p, 6);
    EXPECT_TRUE(rest.rfind("&amp;", 0) == 0 || rest.rfind("&lt;", 0) == 0 || rest.rfind("&gt;", 0) == 0 ||
                rest.rfind("&quot;", 0) == 0 || rest.rfind("&#", 0) == 0)
        << "raw & at " << p << ": " << s.substr(p, 20);
  }
  for (const char* tag : {"g", "text", "title"}) {
    EXPECT_EQ(Count(s, std::string("<") + tag + ">") + Count(s, std::string("<") + tag + " "),
              Count(s, std::string("</") + tag + ">"))
        << tag;
  }
}

TEST(SvgPlot, EscapesMarkupAndControlCharacters) {
  EXPECT_EQ(Escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(Escape(std::string("x\x01y")), "x\xEF\xBF\xBDy");
  EXPECT_EQ(Escape("\xCF\x84 ok"), "\xCF\x84 ok");  // UTF-8 passes through
}

TEST(SvgPlot, NumbersAreShortAndDeterministic) {
  EXPECT_EQ(Num(0.1 + 0.2), "0.3");
  EXPECT_EQ(Num(-0.0), "0");
  EXPECT_EQ(Num(1.0), "1");
  EXPECT_EQ(Num(0.333333333, 3), "0.333");
  EXPECT_EQ(Num(NAN), "nan");
  EXPECT_EQ(Num(12345678.0), "1.235e+07");
}

TEST(SvgPlot, NiceTicks) {
  EXPECT_EQ(NiceTicks(0, 1), (std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  EXPECT_EQ(NiceTicks(0, 9), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(NiceTicks(0.05, 0.95), (std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  EXPECT_EQ(NiceTicks(0, 3000), (std::vector<double>{0, 500, 1000, 1500, 2000, 2500, 3000}));
  EXPECT_EQ(NiceTicks(3, 3), (std::vector<double>{3}));
  EXPECT_EQ(NiceTicks(-1, 1, 4), (std::vector<double>{-1, -0.5, 0, 0.5, 1}));
  const auto t = NiceTicks(0, 0.3, 3);
  ASSERT_FALSE(t.empty());
  EXPECT_DOUBLE_EQ(t.back(), 0.3);
}

TEST(SvgPlot, LinePlotDrawsEverySeriesWithLegendAndEscapedNames) {
  PlotOptions o;
  o.title = "rate vs <demos>";
  o.x_label = "demonstrations";
  o.y_label = "rate";
  const std::vector<Series> series = {{"cup & handle", {{1, 0.6}, {2, 0.8}, {3, 0.9}}, true},
                                      {"bulb", {{1, 0.2}, {2, NAN}, {3, 0.7}}, true}};
  const std::string s = LinePlot(series, o);
  ExpectWellFormedSvg(s);
  EXPECT_NE(s.find("data-kind=\"line\""), std::string::npos);
  EXPECT_EQ(Count(s, "<polyline"), 2);
  EXPECT_EQ(Count(s, "<circle"), 5);  // the NaN point is skipped
  EXPECT_NE(s.find("cup &amp; handle"), std::string::npos);
  EXPECT_NE(s.find("rate vs &lt;demos&gt;"), std::string::npos);
  EXPECT_NE(s.find(">demonstrations</text>"), std::string::npos);
  EXPECT_EQ(s, LinePlot(series, o));  // deterministic
}

TEST(SvgPlot, RocPlotHasUnitAxesAndTheChanceDiagonal) {
  PlotOptions o;
  o.title = "ROC";
  const std::string s = RocPlot({{"TrustNet (0.91)", {{0, 0}, {0.1, 0.6}, {1, 1}}, false}}, o);
  ExpectWellFormedSvg(s);
  EXPECT_NE(s.find("data-kind=\"roc\""), std::string::npos);
  EXPECT_NE(s.find("class=\"diagonal\""), std::string::npos);
  EXPECT_NE(s.find("false-positive rate"), std::string::npos);
  EXPECT_NE(s.find("true-positive rate"), std::string::npos);
  // (0, 0) is the plot area's bottom-left corner: left 58 px, bottom 300 - 40 px.
  EXPECT_NE(s.find("points=\"58.0,260.0 "), std::string::npos) << s;
  EXPECT_EQ(Count(s, "<circle"), 0);
}

TEST(SvgPlot, HistogramDrawsNonEmptyBinsAndRejectsBadEdges) {
  PlotOptions o;
  o.title = "tau";
  const std::vector<double> edges = {0, 0.25, 0.5, 0.75, 1};
  const std::string s = Histogram(edges, {{"right", {5, 3, 0, 1}}, {"wrong", {0, 1, 2, 6}}}, o);
  ExpectWellFormedSvg(s);
  EXPECT_EQ(Count(s, "<rect x="), 6 + 1 + 2);  // 6 bars, the background, the axis box, the legend box
  EXPECT_NE(s.find("wrong [0.75, 1): 6"), std::string::npos);
  EXPECT_NE(Histogram({0, 1}, {{"a", {1, 2}}}, o).find("no data"), std::string::npos);
  EXPECT_NE(Histogram({0, 0}, {{"a", {1}}}, o).find("no data"), std::string::npos);
}

TEST(SvgPlot, ReliabilityDiagramDrawsOneBarAndGapPerBin) {
  PlotOptions o;
  const std::string s = ReliabilityDiagram({{0.1, 0.05, 20}, {0.5, 0.55, 10}, {0.9, 0.8, 4}}, o);
  ExpectWellFormedSvg(s);
  EXPECT_NE(s.find("data-kind=\"reliability\""), std::string::npos);
  EXPECT_NE(s.find("confidence 0.9: accuracy 0.8, n = 4"), std::string::npos);
  EXPECT_EQ(Count(s, "stroke=\"#D55E00\" stroke-width=\"2\"/>"), 3);
  EXPECT_NE(ReliabilityDiagram({}, o).find("no data"), std::string::npos);
}

TEST(SvgPlot, BarChartShowsMissingValuesAsNotApplicable) {
  PlotOptions o;
  o.title = "per entry";
  o.y_min = 0;
  const std::string s = BarChart({"a", "b<>", "c"}, {{"rate", {1.0, std::nullopt, 0.0}, ""}}, o);
  ExpectWellFormedSvg(s);
  EXPECT_NE(s.find(">n/a</text>"), std::string::npos);
  EXPECT_NE(s.find("b&lt;&gt;"), std::string::npos);
  EXPECT_NE(s.find("<title>a / rate: 1</title>"), std::string::npos);
  EXPECT_NE(s.find("<title>c / rate: 0</title>"), std::string::npos);
  // All-zero data with y_min = 0 keeps the axis at [0, 1], not [-1, 1].
  const std::string z = BarChart({"q"}, {{"asked", {0.0}, ""}}, o);
  EXPECT_EQ(z.find(">-1</text>"), std::string::npos) << z;
  EXPECT_NE(z.find(">1</text>"), std::string::npos);
}

TEST(SvgPlot, EmptyPlotsSayNoData) {
  PlotOptions o;
  EXPECT_NE(LinePlot({}, o).find("no data"), std::string::npos);
  EXPECT_NE(BarChart({}, {}, o).find("no data"), std::string::npos);
  ExpectWellFormedSvg(LinePlot({}, o));
}

TEST(SvgPlot, PaletteCycles) {
  EXPECT_EQ(PaletteColour(0), PaletteColour(8));
  EXPECT_NE(PaletteColour(0), PaletteColour(1));
  EXPECT_EQ(PaletteColour(-1), PaletteColour(7));
}

}  // namespace
}  // namespace irl::reports::svg
