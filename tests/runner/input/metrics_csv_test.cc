// The decisions CSV of `irlbench metrics` (runner/input/metrics_csv.h): the fixtures of
// tests/data/metrics/ (good_*.csv parse, bad_*.csv fail naming the file and the line), and
// the format rules on inline text.
#include "runner/input/metrics_csv.h"

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;
using reports::TrustDecision;

const fs::path kMetricsData = fs::path(irl::test_support::TestDataDir()) / "metrics";

// The message of the InputError that parsing text throws ("" if none is thrown).
std::string ErrorOf(const std::string& text, const std::string& file = "d.csv") {
  try {
    (void)ParseMetricsCsv(text, file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool Has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

// An error message must be printable and embeddable in a JSON report.
void ExpectUsableMessage(const std::string& what) {
  EXPECT_FALSE(what.empty());
  EXPECT_NO_THROW((void)nlohmann::json(what).dump()) << "not valid UTF-8: " << what;
  for (const char c : what) EXPECT_GE(static_cast<unsigned char>(c), 0x20u) << "control byte in: " << what;
}

TEST(MetricsCsv, ReadsTheReferenceVector) {
  const std::vector<TrustDecision> d = ReadMetricsCsv((kMetricsData / "good_v2_mixed.csv").string());
  ASSERT_EQ(d.size(), 8u);
  EXPECT_DOUBLE_EQ(d[0].tau, .05);
  EXPECT_FALSE(d[0].wrong);
  EXPECT_DOUBLE_EQ(d[2].tau, .35);
  EXPECT_TRUE(d[2].wrong);
  EXPECT_DOUBLE_EQ(d[7].tau, .95);
}

// Columns in another order, extra (quoted, with commas and quotes) columns, CRLF, a BOM and no
// final line break give the same decisions as the plain file.
TEST(MetricsCsv, ExtraColumnsAnyOrderCrlfBomNoFinalNewline) {
  const auto plain = ReadMetricsCsv((kMetricsData / "good_v3_ties.csv").string());
  const auto fancy = ReadMetricsCsv((kMetricsData / "good_v3_extra_columns_crlf_bom.csv").string());
  ASSERT_EQ(plain.size(), fancy.size());
  for (std::size_t i = 0; i < plain.size(); ++i) {
    EXPECT_EQ(plain[i].tau, fancy[i].tau) << i;
    EXPECT_EQ(plain[i].wrong, fancy[i].wrong) << i;
  }
}

TEST(MetricsCsv, EveryGoodFixtureParses) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kMetricsData)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("good_", 0) != 0) continue;
    ++n;
    EXPECT_NO_THROW((void)ReadMetricsCsv(e.path().string())) << name;
  }
  EXPECT_GE(n, 8);
}

struct BadCase {
  const char* file;
  const char* key;      // InputError::key()
  const char* message;  // a part of what()
};

class BadMetricsCsv : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadMetricsCsv, FailsNamingTheFileAndLine) {
  const BadCase& c = GetParam();
  const std::string path = (kMetricsData / c.file).string();
  try {
    (void)ReadMetricsCsv(path);
    FAIL() << c.file << " was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_TRUE(Has(e.what(), c.message)) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    ExpectUsableMessage(e.what());
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BadMetricsCsv,
    ::testing::Values(
        BadCase{"bad_wrong_is_2.csv", "line 7", "wrong must be 0 or 1 (1 = the grasp failed), got \"2\""},
        BadCase{"bad_wrong_is_true.csv", "line 2", "wrong must be 0 or 1 (1 = the grasp failed), got \"true\""},
        BadCase{"bad_tau_nan.csv", "line 3", "tau must be a finite number, got \"nan\""},
        BadCase{"bad_tau_inf.csv", "line 3", "tau must be a finite number, got \"-inf\""},
        BadCase{"bad_tau_not_a_number.csv", "line 4", "tau must be a decimal number, got \"high\""},
        BadCase{"bad_tau_empty.csv", "line 2", "tau is empty"},
        BadCase{"bad_tau_too_large.csv", "line 2", "tau is out of the range of a double, got \"1e400\""},
        BadCase{"bad_missing_column.csv", "line 1", "the header has no column `wrong`"},
        BadCase{"bad_duplicate_column.csv", "line 1", "column `tau` appears twice in the header (columns 1 and 3)"},
        BadCase{"bad_header_only.csv", "", "no decisions"},
        BadCase{"bad_empty.csv", "", "the file is empty"},
        BadCase{"bad_blank_line.csv", "line 3", "blank line"},
        BadCase{"bad_two_trailing_newlines.csv", "line 4", "blank line"},
        BadCase{"bad_field_count.csv", "line 3", "2 field(s), but the header has 3 column(s)"},
        BadCase{"bad_invalid_utf8.csv", "line 3", "tau must be a decimal number, got \"\\xFF\\xFE0.2\""},
        BadCase{"bad_lone_cr.csv", "line 1", "carriage return (\\r) at byte 10 is not followed by a line feed"},
        BadCase{"bad_unterminated_quote.csv", "line 2", "field 3 opens a quote at byte 7 that is not closed"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string name = info.param.file;
      name = name.substr(4, name.size() - 8);  // bad_X.csv -> X
      for (char& ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return name;
    });

TEST(MetricsCsv, EveryBadFixtureIsCovered) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kMetricsData)) {
    if (e.path().filename().string().rfind("bad_", 0) == 0) ++n;
  }
  EXPECT_EQ(n, 17) << "add the new bad_*.csv to BadMetricsCsv";
}

TEST(MetricsCsv, NumberForms) {
  const auto d = ParseMetricsCsv("tau,wrong\n.5,0\n+0.25,1\n-2,0\n1e-3,1\n2.5E+1,0\n 0.75 ,\t1\n\"0.125\",\"0\"\n", "x");
  ASSERT_EQ(d.size(), 7u);
  EXPECT_EQ(d[0].tau, .5);
  EXPECT_EQ(d[1].tau, .25);
  EXPECT_EQ(d[2].tau, -2.0);
  EXPECT_EQ(d[3].tau, 1e-3);
  EXPECT_EQ(d[4].tau, 25.0);
  EXPECT_EQ(d[5].tau, .75);
  EXPECT_TRUE(d[5].wrong);
  EXPECT_EQ(d[6].tau, .125);
}

TEST(MetricsCsv, RejectedNumberForms) {
  for (const char* tau : {"NaN", "-nan", "inf", "Infinity", "+inf", "0x1p-2", "1,5", "1.2.3", "--1", "+-1", "1e",
                          "e5", ".", "-", "+", "0.5%", "1 2"}) {
    const std::string text = std::string("tau,wrong\n\"") + tau + "\",0\n";
    const std::string e = ErrorOf(text);
    EXPECT_TRUE(Has(e, "d.csv: line 2: tau must be a")) << tau << " -> " << e;
    ExpectUsableMessage(e);
  }
  for (const char* wrong : {"2", "-1", "0.0", "1.0", "yes", "", "01", "true"}) {
    const std::string e = ErrorOf(std::string("tau,wrong\n0.5,\"") + wrong + "\"\n");
    EXPECT_TRUE(Has(e, "d.csv: line 2: wrong must be 0 or 1")) << wrong << " -> " << e;
  }
}

TEST(MetricsCsv, HeaderRules) {
  EXPECT_TRUE(Has(ErrorOf("Tau,wrong\n0.1,0\n"), "column 1 is \"Tau\": did you mean `tau`"));
  EXPECT_TRUE(Has(ErrorOf("tau,wrongs\n0.1,0\n"), "did you mean `wrong`"));
  EXPECT_TRUE(Has(ErrorOf("a,b\n1,0\n"), "the header has no column `tau`"));
  EXPECT_TRUE(Has(ErrorOf("   \n0.1,0\n"), "line 1: the header line is blank"));
  EXPECT_TRUE(Has(ErrorOf("\xEF\xBB\xBF"), "the file is empty"));
  // Spaces around names and quoted names are fine; an empty extra column too.
  EXPECT_EQ(ParseMetricsCsv(" wrong , \"tau\",\n1,0.5,\n", "x").size(), 1u);
  // A header of invalid UTF-8 names is quoted escaped.
  const std::string e = ErrorOf("\xC3\x28,\x01\n1,0\n");
  EXPECT_TRUE(Has(e, "\\xC3(")) << e;
  EXPECT_TRUE(Has(e, "\\x01")) << e;
  ExpectUsableMessage(e);
}

TEST(MetricsCsv, LongFieldsAreCutInMessages) {
  const std::string e = ErrorOf("tau,wrong\n" + std::string(5000, '9') + "x,0\n");
  EXPECT_TRUE(Has(e, "...\"")) << e;
  EXPECT_LT(e.size(), 200u) << e;
}

TEST(MetricsCsv, QuotedFieldsWithCommasAndQuotes) {
  const auto d = ParseMetricsCsv("note,tau,wrong\n\"a, \"\"b\"\"\",0.5,1\n  \"x\"  ,0.25,0\n", "x");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].tau, .5);
  EXPECT_TRUE(d[0].wrong);
  EXPECT_TRUE(Has(ErrorOf("note,tau,wrong\n\"a\"b,0.5,1\n"), "line 2: field 1 has text after its closing quote"));
}

TEST(MetricsCsv, MissingOrDirectoryFile) {
  try {
    (void)ReadMetricsCsv((kMetricsData / "no_such.csv").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.what(), "no_such.csv: no such file")) << e.what();
  }
  try {
    (void)ReadMetricsCsv(kMetricsData.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.what(), "is a directory; expected a CSV file")) << e.what();
  }
}

}  // namespace
}  // namespace irl::runner
