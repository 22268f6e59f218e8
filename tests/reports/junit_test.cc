// The JUnit writer: counts, escaping, failures and errors.
#include "reports/junit.h"

#include <gtest/gtest.h>

namespace irl::reports {
namespace {

TEST(Junit, EscapesMarkupQuotesAndControlCharacters) {
  EXPECT_EQ(XmlEscape("a<b & c>\"d\" 'e'"), "a&lt;b &amp; c&gt;&quot;d&quot; &apos;e&apos;");
  EXPECT_EQ(XmlEscape(std::string("x\x01y\x1bz", 5)), "xyz");
  EXPECT_EQ(XmlEscape("line\nnext"), "line&#10;next");
  EXPECT_EQ(XmlEscape("caf\xC3\xA9"), "caf\xC3\xA9");           // valid UTF-8 kept
  EXPECT_EQ(XmlEscape("bad \xFF byte"), "bad \xEF\xBF\xBD byte");  // invalid -> U+FFFD
  EXPECT_EQ(XmlEscape("\xC3"), "\xEF\xBF\xBD");                    // truncated sequence
}

TEST(Junit, WritesOneCasePerThresholdWithTotals) {
  JunitSuite s;
  s.name = "ci";
  JunitCase ok;
  ok.classname = "ci.pick_cup";
  ok.name = "physics_warnings";
  JunitCase fail = ok;
  fail.name = "grasp_in_authorised_rate";
  fail.status = JunitCase::Status::kFailure;
  fail.type = "threshold";
  fail.message = "grasp_in_authorised_rate = 0 < min 1";
  JunitCase err;
  err.classname = "ci.crash";
  err.name = "episode";
  err.status = JunitCase::Status::kError;
  err.type = "crash";
  err.message = "killed by signal SIGSEGV";
  err.detail = "stderr <tail>\n";
  s.cases = {ok, fail, err};
  const JunitTotals t = CountJunit(s);
  EXPECT_EQ(t.tests, 3);
  EXPECT_EQ(t.failures, 1);
  EXPECT_EQ(t.errors, 1);
  const std::string x = WriteJunitXml(s);
  EXPECT_EQ(x,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<testsuites name=\"ci\" tests=\"3\" failures=\"1\" errors=\"1\">\n"
            "  <testsuite name=\"ci\" tests=\"3\" failures=\"1\" errors=\"1\" skipped=\"0\">\n"
            "    <testcase classname=\"ci.pick_cup\" name=\"physics_warnings\"/>\n"
            "    <testcase classname=\"ci.pick_cup\" name=\"grasp_in_authorised_rate\">\n"
            "      <failure message=\"grasp_in_authorised_rate = 0 &lt; min 1\" type=\"threshold\"/>\n"
            "    </testcase>\n"
            "    <testcase classname=\"ci.crash\" name=\"episode\">\n"
            "      <error message=\"killed by signal SIGSEGV\" type=\"crash\">stderr &lt;tail&gt;\n"
            "</error>\n"
            "    </testcase>\n"
            "  </testsuite>\n"
            "</testsuites>\n");
}

}  // namespace
}  // namespace irl::reports
