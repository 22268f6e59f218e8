#include "runner/input/metrics_csv.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>

#include "runner/input/json_reader.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxQuotedBytes = 40;  // input quoted in a message, before "..."

// Input bytes for a message: invalid UTF-8 and control bytes as \xNN, at most
// kMaxQuotedBytes (then "..."), in double quotes.
std::string Quote(const std::string& raw) {
  const std::string valid = EscapeInvalidUtf8(raw);
  std::string out;
  for (const char c : valid) {
    const auto b = static_cast<unsigned char>(c);
    if (b < 0x20 || b == 0x7F) {
      static const char kHex[] = "0123456789ABCDEF";
      out += "\\x";
      out += kHex[b >> 4];
      out += kHex[b & 0xF];
    } else {
      out += c;
    }
  }
  const std::string cut = Utf8Prefix(out, kMaxQuotedBytes);
  return "\"" + cut + (cut.size() < out.size() ? "..." : "") + "\"";
}

std::string LineKey(std::size_t line) { return "line " + std::to_string(line); }

bool IsBlank(char c) { return c == ' ' || c == '\t'; }

std::string Trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && IsBlank(s[b])) ++b;
  while (e > b && IsBlank(s[e - 1])) --e;
  return s.substr(b, e - b);
}

// The fields of one line (without its line break): comma-separated, each optionally
// double-quoted, spaces and tabs around a field dropped.
std::vector<std::string> SplitFields(const std::string& line, const std::string& file, std::size_t line_no) {
  std::vector<std::string> fields;
  std::size_t i = 0;
  while (true) {
    while (i < line.size() && IsBlank(line[i])) ++i;
    std::string field;
    if (i < line.size() && line[i] == '"') {
      const std::size_t open = i++;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            field += '"';
            i += 2;
            continue;
          }
          ++i;
          closed = true;
          break;
        }
        field += line[i++];
      }
      if (!closed) {
        throw InputError(file, LineKey(line_no),
                         "field " + std::to_string(fields.size() + 1) + " opens a quote at byte " +
                             std::to_string(open + 1) +
                             " that is not closed on this line (a quoted field cannot span lines)");
      }
      while (i < line.size() && IsBlank(line[i])) ++i;
      if (i < line.size() && line[i] != ',') {
        throw InputError(file, LineKey(line_no),
                         "field " + std::to_string(fields.size() + 1) + " has text after its closing quote: " +
                             Quote(line.substr(i)));
      }
    } else {
      const std::size_t start = i;
      while (i < line.size() && line[i] != ',') ++i;
      field = Trim(line.substr(start, i - start));
    }
    fields.push_back(std::move(field));
    if (i >= line.size()) break;
    ++i;  // the comma; a trailing comma gives a last, empty field
  }
  return fields;
}

struct Columns {
  std::size_t tau = 0;
  std::size_t wrong = 0;
  std::size_t count = 0;
  std::vector<std::string> names;
};

Columns ReadHeader(const std::string& line, const std::string& file) {
  Columns c;
  c.names = SplitFields(line, file, 1);
  c.count = c.names.size();
  std::optional<std::size_t> tau, wrong;
  for (std::size_t i = 0; i < c.names.size(); ++i) {
    for (auto [name, slot] : {std::pair{"tau", &tau}, std::pair{"wrong", &wrong}}) {
      if (c.names[i] != name) continue;
      if (*slot) {
        throw InputError(file, LineKey(1),
                         std::string("column `") + name + "` appears twice in the header (columns " +
                             std::to_string(**slot + 1) + " and " + std::to_string(i + 1) + "); keep one");
      }
      *slot = i;
    }
  }
  std::vector<std::string> shown;  // the names found, escaped, at most 10
  for (const std::string& n : c.names) {
    if (shown.size() == 10) break;
    const std::string q = Quote(n);
    shown.push_back(q.substr(1, q.size() - 2));
  }
  for (auto [name, slot] : {std::pair{"tau", &tau}, std::pair{"wrong", &wrong}}) {
    if (*slot) continue;
    std::string hint;
    for (std::size_t i = 0; i < c.names.size() && hint.empty(); ++i) {
      // Names of 1-2 bytes are too short to be a likely typo of either.
      if (c.names[i].size() < 3 || c.names[i] == "tau" || c.names[i] == "wrong") continue;
      if (!DidYouMean(c.names[i], {name}).empty()) {
        std::string lower = c.names[i];
        for (char& ch : lower) ch = static_cast<char>(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
        hint = "; column " + std::to_string(i + 1) + " is " + Quote(c.names[i]) + ": did you mean `" + name + "`" +
               (lower == name ? " (names are case-sensitive)?" : "?");
      }
    }
    throw InputError(file, LineKey(1),
                     std::string("the header has no column `") + name +
                         "`; expected a header line naming the columns `tau` and `wrong` (in any order), found " +
                         JoinQuoted(shown) + (c.names.size() > shown.size() ? ", ..." : "") + hint);
  }
  c.tau = *tau;
  c.wrong = *wrong;
  return c;
}

double ParseTau(const std::string& raw, const std::string& file, std::size_t line_no) {
  const std::string s = Trim(raw);
  auto fail = [&](const std::string& why) -> double {
    throw InputError(file, LineKey(line_no), "tau " + why + ", got " + Quote(raw));
  };
  if (s.empty()) throw InputError(file, LineKey(line_no), "tau is empty; expected a finite number");
  std::size_t begin = 0;
  if (s[0] == '+') begin = 1;  // from_chars takes '-' but not '+'
  // Digits, a point and an exponent only: from_chars would also take "nan" and "inf".
  for (std::size_t i = begin; i < s.size(); ++i) {
    const char c = s[i];
    const bool ok = (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' ||
                    ((c == '-' || c == '+') && i > begin) || (c == '-' && i == 0);
    if (!ok) {
      const std::string lower = [&] {
        std::string l;
        for (char ch : s.substr(begin)) l += static_cast<char>(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
        return l;
      }();
      const bool non_finite = lower == "nan" || lower == "-nan" || lower == "inf" || lower == "-inf" ||
                              lower == "infinity" || lower == "-infinity";
      fail(non_finite ? "must be a finite number" : "must be a decimal number");
    }
  }
  double v = 0.0;
  const char* first = s.data() + begin;
  const char* last = s.data() + s.size();
  if (begin == 1 && first < last && *first == '-') fail("must be a decimal number");  // "+-1"
  const auto [ptr, ec] = std::from_chars(first, last, v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) fail("is out of the range of a double");
  if (ec != std::errc() || ptr != last) fail("must be a decimal number");
  if (!std::isfinite(v)) fail("must be a finite number");
  return v;
}

bool ParseWrong(const std::string& raw, const std::string& file, std::size_t line_no) {
  const std::string s = Trim(raw);
  if (s == "0") return false;
  if (s == "1") return true;
  throw InputError(file, LineKey(line_no),
                   "wrong must be 0 or 1 (1 = the grasp failed), got " + Quote(raw));
}

}  // namespace

std::vector<reports::TrustDecision> ParseMetricsCsv(const std::string& text, const std::string& file) {
  std::size_t pos = 0;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) pos = 3;  // UTF-8 byte-order mark
  if (pos == text.size()) {
    throw InputError(file, "",
                     "the file is empty; expected a header line naming the columns `tau` and `wrong`, then one "
                     "line per decision");
  }
  std::vector<reports::TrustDecision> decisions;
  std::optional<Columns> columns;
  std::size_t line_no = 0;
  while (pos < text.size()) {
    ++line_no;
    std::size_t end = text.find('\n', pos);
    const std::size_t next = end == std::string::npos ? text.size() : end + 1;
    if (end == std::string::npos) end = text.size();
    if (end > pos && text[end - 1] == '\r') --end;  // CRLF
    std::string line = text.substr(pos, end - pos);
    pos = next;
    const std::size_t cr = line.find('\r');
    if (cr != std::string::npos) {
      throw InputError(file, LineKey(line_no),
                       "a carriage return (\\r) at byte " + std::to_string(cr + 1) +
                           " is not followed by a line feed; lines must end with LF or CRLF");
    }
    if (Trim(line).empty()) {
      throw InputError(file, LineKey(line_no),
                       line_no == 1 ? std::string("the header line is blank; expected the column names, e.g. "
                                                  "`tau,wrong`")
                                    : std::string("blank line; every line after the header must be one decision "
                                                  "(only one line break may end the file)"));
    }
    if (!columns) {
      columns = ReadHeader(line, file);
      continue;
    }
    const std::vector<std::string> fields = SplitFields(line, file, line_no);
    if (fields.size() != columns->count) {
      throw InputError(file, LineKey(line_no),
                       std::to_string(fields.size()) + " field(s), but the header has " +
                           std::to_string(columns->count) + " column(s)");
    }
    reports::TrustDecision d;
    d.tau = ParseTau(fields[columns->tau], file, line_no);
    d.wrong = ParseWrong(fields[columns->wrong], file, line_no);
    decisions.push_back(d);
  }
  if (decisions.empty()) {
    throw InputError(file, "",
                     "no decisions: the file has a header line but no data line; expected one line per "
                     "decision (tau, wrong)");
  }
  return decisions;
}

std::vector<reports::TrustDecision> ReadMetricsCsv(const std::string& path) {
  const std::string label = EscapeInvalidUtf8(path);
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(label, "", "no such file");
  if (fs::is_directory(status)) throw InputError(label, "", "is a directory; expected a CSV file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(label, "", "cannot be opened for reading (permissions?)");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw InputError(label, "", "read failed");
  return ParseMetricsCsv(bytes.str(), label);
}

}  // namespace irl::runner
