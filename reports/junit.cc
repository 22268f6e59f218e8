#include "reports/junit.h"

#include <cstdint>

namespace irl::reports {
namespace {

const char* kReplacement = "\xEF\xBF\xBD";  // U+FFFD

// The length of a valid UTF-8 sequence at s[i] that XML 1.0 allows, or 0.
std::size_t ValidUtf8(const std::string& s, std::size_t i) {
  const auto b = static_cast<unsigned char>(s[i]);
  std::size_t n = 0;
  std::uint32_t cp = 0;
  if (b < 0x80) return 1;
  if ((b & 0xE0) == 0xC0) n = 2, cp = b & 0x1F;
  else if ((b & 0xF0) == 0xE0) n = 3, cp = b & 0x0F;
  else if ((b & 0xF8) == 0xF0) n = 4, cp = b & 0x07;
  else return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const auto c = static_cast<unsigned char>(s[i + k]);
    if ((c & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (c & 0x3F);
  }
  const bool overlong = (n == 2 && cp < 0x80) || (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
  if (overlong || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF) || cp == 0xFFFE || cp == 0xFFFF) {
    return 0;
  }
  return n;
}

std::string Escape(const std::string& text, bool attribute);

std::string Attr(const char* key, const std::string& value) {
  return std::string(" ") + key + "=\"" + XmlEscape(value) + "\"";
}

std::string Escape(const std::string& text, bool attribute) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x80) {
      switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        case '\t': out += attribute ? "&#9;" : "\t"; break;
        case '\n': out += attribute ? "&#10;" : "\n"; break;
        case '\r': out += "&#13;"; break;
        default:
          if (u >= 0x20 && u != 0x7F) out += c;  // other control characters are dropped
      }
      ++i;
      continue;
    }
    const std::size_t n = ValidUtf8(text, i);
    if (n == 0) {
      out += kReplacement;
      ++i;
    } else {
      out.append(text, i, n);
      i += n;
    }
  }
  return out;
}

}  // namespace

std::string XmlEscape(const std::string& text) { return Escape(text, /*attribute=*/true); }

JunitTotals CountJunit(const JunitSuite& suite) {
  JunitTotals t;
  for (const JunitCase& c : suite.cases) {
    ++t.tests;
    if (c.status == JunitCase::Status::kFailure) ++t.failures;
    if (c.status == JunitCase::Status::kError) ++t.errors;
  }
  return t;
}

std::string WriteJunitXml(const JunitSuite& suite) {
  const JunitTotals t = CountJunit(suite);
  const auto totals = [&t]() {
    return Attr("tests", std::to_string(t.tests)) + Attr("failures", std::to_string(t.failures)) +
           Attr("errors", std::to_string(t.errors));
  };
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites" + Attr("name", suite.name) + totals() + ">\n";
  x += "  <testsuite" + Attr("name", suite.name) + totals() + Attr("skipped", "0") + ">\n";
  for (const JunitCase& c : suite.cases) {
    x += "    <testcase" + Attr("classname", c.classname) + Attr("name", c.name);
    if (c.status == JunitCase::Status::kPassed) {
      x += "/>\n";
      continue;
    }
    const char* tag = c.status == JunitCase::Status::kFailure ? "failure" : "error";
    x += ">\n      <" + std::string(tag) + Attr("message", c.message) + Attr("type", c.type);
    if (c.detail.empty()) {
      x += "/>\n";
    } else {
      x += ">" + Escape(c.detail, /*attribute=*/false) + "</" + tag + ">\n";
    }
    x += "    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

}  // namespace irl::reports
