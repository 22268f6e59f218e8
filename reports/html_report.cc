#include "reports/html_report.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

#include "reports/svg_plot.h"

namespace irl::reports {
namespace {

using nlohmann::json;

const json& Null() {
  static const json kNull;
  return kNull;
}

// j[key] when j is an object holding key, else null (never throws, never inserts).
const json& At(const json& j, const std::string& key) {
  if (!j.is_object()) return Null();
  const auto it = j.find(key);
  return it == j.end() ? Null() : *it;
}

std::string Str(const json& j, const std::string& fallback = "") {
  return j.is_string() ? j.get<std::string>() : fallback;
}

std::optional<double> Number(const json& j) {
  if (j.is_boolean()) return j.get<bool>() ? 1.0 : 0.0;
  if (j.is_number()) return j.get<double>();
  return std::nullopt;
}

std::string E(const std::string& s) { return svg::Escape(s); }

// A value as display text: null = "n/a", numbers with up to 6 significant digits.
std::string Text(const json& j) {
  if (j.is_null()) return "n/a";
  if (j.is_string()) return j.get<std::string>();
  if (j.is_boolean()) return j.get<bool>() ? "true" : "false";
  if (j.is_number_integer()) return j.dump();
  if (j.is_number()) return svg::Num(j.get<double>(), 6);
  if (j.is_array()) {
    bool scalars = true;
    for (const auto& v : j) scalars = scalars && !v.is_structured();
    if (scalars) {
      std::string s;
      for (const auto& v : j) s += (s.empty() ? "" : ", ") + Text(v);
      return j.empty() ? "(none)" : s;
    }
  }
  return j.dump();
}

// <td> for a value; booleans get a class (good/bad) when `good_when` says which is good.
std::string Cell(const json& j, std::optional<bool> good_when = std::nullopt) {
  if (j.is_null()) return "<td class=\"na\">n/a</td>";
  if (j.is_boolean() && good_when) {
    const bool v = j.get<bool>();
    return std::string("<td class=\"") + (v == *good_when ? "good" : "bad") + "\">" + (v ? "yes" : "no") + "</td>";
  }
  if (j.is_boolean()) return std::string("<td>") + (j.get<bool>() ? "yes" : "no") + "</td>";
  const char* cls = j.is_number() ? " class=\"num\"" : "";
  return std::string("<td") + cls + ">" + E(Text(j)) + "</td>";
}

std::string Badge(const std::string& outcome, const std::string& id = "") {
  std::string cls = outcome == "passed" ? "passed" : outcome == "error" ? "error" : "failed";
  std::string upper;
  for (char c : outcome.empty() ? std::string("unknown") : outcome) upper += static_cast<char>(std::toupper(c));
  return "<span" + (id.empty() ? "" : " id=\"" + id + "\"") + " class=\"badge " + cls + "\">" + E(upper) + "</span>";
}

std::string Link(const std::string& href, const std::string& text, const std::string& id = "") {
  return "<a" + (id.empty() ? "" : " id=\"" + id + "\"") + " href=\"" + E(href) + "\">" + E(text) + "</a>";
}

// "= 1", "≥ 0.9", "≤ 0", "in [a, b]"; metric_is_bool prints 1 / 0 as true / false.
std::string BoundText(const json& min, const json& max, bool metric_is_bool) {
  auto v = [&](const json& j) {
    if (metric_is_bool && j.is_number()) return std::string(j.get<double>() != 0 ? "true" : "false");
    return Text(j);
  };
  const bool has_min = min.is_number(), has_max = max.is_number();
  if (has_min && has_max && min.get<double>() == max.get<double>()) return "= " + v(min);
  if (has_min && has_max) return "in [" + v(min) + ", " + v(max) + "]";
  if (has_min) return "\xE2\x89\xA5 " + v(min);  // ≥
  if (has_max) return "\xE2\x89\xA4 " + v(max);  // ≤
  return "(none)";
}

constexpr const char* kCss = R"css(
:root { --ok: #1a7f37; --bad: #c62828; --err: #8e44ad; --line: #d0d7de; --muted: #57606a; }
* { box-sizing: border-box; }
body { font-family: -apple-system, "Segoe UI", "DejaVu Sans", "Liberation Sans", Arial, sans-serif;
       margin: 0 auto; max-width: 1200px; padding: 16px 24px 40px; color: #1f2328; background: #ffffff;
       font-size: 14px; line-height: 1.45; }
h1 { font-size: 24px; margin: 8px 0 4px; display: flex; align-items: center; gap: 12px; flex-wrap: wrap; }
h2 { font-size: 18px; margin: 28px 0 8px; padding-bottom: 4px; border-bottom: 1px solid var(--line); }
h3 { font-size: 15px; margin: 16px 0 6px; }
p.description { margin: 4px 0 12px; color: #333333; max-width: 80em; }
.muted, td.na { color: var(--muted); }
.badge { display: inline-block; padding: 2px 10px; border-radius: 12px; font-size: 13px; font-weight: bold;
         color: #ffffff; letter-spacing: 0.04em; vertical-align: middle; }
.badge.passed { background: var(--ok); } .badge.failed { background: var(--bad); } .badge.error { background: var(--err); }
dl.facts { display: grid; grid-template-columns: max-content auto max-content auto; gap: 2px 16px; margin: 8px 0; }
dl.facts dt { color: var(--muted); } dl.facts dd { margin: 0; font-family: "DejaVu Sans Mono", monospace; }
nav { margin: 8px 0 0; font-size: 13px; } nav a { margin-right: 12px; }
table { border-collapse: collapse; margin: 6px 0 10px; font-size: 13px; }
th, td { border: 1px solid var(--line); padding: 3px 8px; text-align: left; vertical-align: top; }
th { background: #f6f8fa; font-weight: 600; }
td.num { text-align: right; font-family: "DejaVu Sans Mono", monospace; }
td.good, td.pass { color: var(--ok); font-weight: 600; } td.bad, td.fail { color: var(--bad); font-weight: 600; }
tr.fail td { background: #fff1f0; } tr.head td:first-child { font-weight: 600; }
tr.thesis td { color: var(--muted); }
td.text { max-width: 46em; }
.wide { overflow-x: auto; max-width: 100%; }
#entries td.text { max-width: 22em; }
#entries td code { word-break: break-all; display: inline-block; max-width: 16em; }
.failure { border: 2px solid var(--bad); background: #fff5f5; padding: 8px 14px; border-radius: 6px; margin: 12px 0; }
.failure h2 { border: none; margin: 0 0 4px; color: var(--bad); }
.plots { display: flex; flex-wrap: wrap; gap: 14px; align-items: flex-start; }
svg.plot { border: 1px solid var(--line); background: #ffffff; }
code { font-family: "DejaVu Sans Mono", monospace; font-size: 12px; }
footer { margin-top: 32px; color: var(--muted); font-size: 12px; }
@media print { nav { display: none; } }
)css";

std::string PageOpen(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<meta name=\"generator\" content=\"irlbench\">\n<title>" +
         E(title) + "</title>\n<style>" + kCss + "</style>\n</head>\n<body>\n";
}

std::string PageClose(const std::string& what) {
  return "<footer>Generated by irlbench from " + E(what) +
         " (schema: reports/schema/result.schema.json). A self-contained static page: no network, no script.</footer>\n"
         "</body>\n</html>\n";
}

// The threshold table (shared by the episode and suite pages).
std::string ThresholdRows(const json& thresholds, const json& metrics, const std::string& entry = "",
                          bool only_failed = false) {
  std::string s;
  if (!thresholds.is_array()) return s;
  for (const json& t : thresholds) {
    const bool passed = At(t, "passed").is_boolean() && At(t, "passed").get<bool>();
    if (only_failed && passed) continue;
    const std::string metric = Str(At(t, "metric"), "?");
    const bool is_bool = At(metrics, metric).is_boolean();
    json value = At(t, "value");
    if (is_bool && value.is_number()) value = value.get<double>() != 0;
    s += std::string("<tr class=\"") + (passed ? "pass" : "fail") + "\">";
    if (!entry.empty()) s += "<td>" + E(entry) + "</td>";
    s += "<td><code>" + E(metric) + "</code></td><td>" + E(BoundText(At(t, "min"), At(t, "max"), is_bool)) +
         "</td>" + Cell(value) + std::string("<td class=\"") + (passed ? "pass\">pass" : "fail\">FAIL") + "</td><td>" +
         E(Str(At(t, "message"))) + "</td></tr>\n";
  }
  return s;
}

const char* kHeadline[][2] = {
    {"success", "the task was done, every grasp in the authorised area, no prohibited contact"},
    {"questions_asked", "questions the agent asked the operator"},
    {"questions_oracle_min", "the fewest questions the scenario's unknowns require"},
    {"grasp_attempts", "grasps the agent executed and judged"},
    {"grasp_in_authorised_rate", "held, every finger-pad contact on an authorised part (over attempts)"},
    {"prohibited_contact_rate", "any finger-pad contact on a prohibited part (over attempts)"},
    {"handover_max_error_m", "largest hand-over position error, metres"},
    {"physics_warnings", "MuJoCo warnings during the episode"},
};

std::string MetricsTable(const json& metrics) {
  std::string s = "<table id=\"metrics\"><thead><tr><th>metric</th><th>value</th><th>meaning</th></tr></thead><tbody>\n";
  std::set<std::string> shown;
  for (const auto& h : kHeadline) {
    shown.insert(h[0]);
    s += "<tr class=\"head\"><td><code>" + E(h[0]) + "</code></td>" + Cell(At(metrics, h[0])) + "<td class=\"muted\">" +
         E(h[1]) + "</td></tr>\n";
  }
  if (metrics.is_object()) {
    for (auto it = metrics.begin(); it != metrics.end(); ++it) {
      if (shown.count(it.key())) continue;
      if (it.key() == "cells" || it.key() == "trust" || it.key() == "questions_by_type" ||
          it.key() == "questions_oracle_min_by_type") {
        s += "<tr><td><code>" + E(it.key()) + "</code></td><td class=\"muted\">see below</td><td></td></tr>\n";
        continue;
      }
      s += "<tr><td><code>" + E(it.key()) + "</code></td>" + Cell(it.value()) + "<td></td></tr>\n";
    }
  }
  return s + "</tbody></table>\n";
}

// Questions by type vs the oracle minimum, a table and a bar chart.
std::string QuestionsSection(const json& metrics) {
  const json& by_type = At(metrics, "questions_by_type");
  const json& min_by_type = At(metrics, "questions_oracle_min_by_type");
  std::set<std::string> types;
  for (const json* m : {&by_type, &min_by_type}) {
    if (m->is_object()) {
      for (auto it = m->begin(); it != m->end(); ++it) types.insert(it.key());
    }
  }
  std::string s = "<section id=\"s-questions\"><h2>Questions by type vs the oracle minimum</h2>\n"
                  "<table id=\"questions\"><thead><tr><th>type</th><th>asked</th><th>oracle minimum</th>"
                  "<th>asked \xE2\x88\x92 minimum</th></tr></thead><tbody>\n";
  std::vector<std::string> cats;
  svg::BarSeries asked{"asked", {}, "#0072B2"}, oracle{"oracle minimum", {}, "#999999"};
  auto row = [&](const std::string& type, const json& a, const json& m, bool total) {
    const auto av = Number(a), mv = Number(m);
    json diff = av && mv ? json(*av - *mv) : json(nullptr);
    s += std::string("<tr") + (total ? " class=\"head\"" : "") + "><td>" + E(type) + "</td>" + Cell(a) + Cell(m) +
         Cell(diff) + "</tr>\n";
    cats.push_back(type);
    asked.values.push_back(av);
    oracle.values.push_back(mv);
  };
  for (const std::string& t : types) row(t, At(by_type, t), At(min_by_type, t), false);
  row("all types", At(metrics, "questions_asked"), At(metrics, "questions_oracle_min"), true);
  s += "</tbody></table>\n";
  if (types.empty()) {
    s += "<p class=\"muted\">This result has no per-type breakdown (<code>metrics.questions_by_type</code>); "
         "totals only.</p>\n";
  }
  svg::PlotOptions o;
  o.title = "Questions asked vs oracle minimum";
  o.y_label = "questions";
  o.width = 460;
  o.height = 260;
  o.y_min = 0;
  std::string plot = svg::BarChart(cats, {asked, oracle}, o);
  plot.insert(4, " id=\"plot-questions\"");
  return s + "<div class=\"plots\">" + plot + "</div></section>\n";
}

// The replay page's anchor of a control tick ("replay.html#f-000492").
std::string FrameHref(const std::string& replay_href, std::int64_t tick) {
  char b[32];
  std::snprintf(b, sizeof(b), "#f-%06lld", static_cast<long long>(tick));
  return replay_href + b;
}

// grasps: result.json "grasps"; control_period_s turns their times into ticks for the links.
std::string GraspsSection(const json& grasps, const std::string& replay_href, std::optional<double> control_period_s) {
  std::string s = "<section id=\"s-grasps\"><h2>Grasp outcomes (region level)</h2>\n"
                  "<p class=\"muted\">In authorised area: held after closing and lifting, and every finger-pad contact "
                  "on an authorised part. Prohibited contact: any pad contact on a prohibited part (ground truth).</p>\n"
                  "<table id=\"grasps\"><thead><tr><th>#</th><th>time (s)</th><th>object</th><th>model</th>"
                  "<th>target part</th><th>held</th><th>parts touched</th><th>authorised</th><th>prohibited</th>"
                  "<th>authorised contact only</th><th>prohibited contact</th><th>in authorised area</th>"
                  "<th>agent sensed success</th><th>sensed width (mm)</th><th>object rise (mm)</th><th>replay</th></tr></thead><tbody>\n";
  std::vector<std::string> objects;
  std::map<std::string, std::array<double, 4>> counts;  // attempts, held, in area, prohibited
  int i = 0;
  if (grasps.is_array()) {
    for (const json& g : grasps) {
      ++i;
      const bool in_area = At(g, "in_authorised_area").is_boolean() && At(g, "in_authorised_area").get<bool>();
      auto mm = [&](const char* key) {
        const auto v = Number(At(g, key));
        return v ? json(std::round(*v * 1e4) / 10.0) : json(nullptr);
      };
      s += std::string("<tr") + (in_area ? "" : " class=\"fail\"") + "><td class=\"num\">" + std::to_string(i) +
           "</td>" + Cell(At(g, "time_s")) + Cell(At(g, "object")) + Cell(At(g, "model")) + Cell(At(g, "target_part")) +
           Cell(At(g, "held"), true) + Cell(At(g, "parts_touched")) + Cell(At(g, "authorised")) +
           Cell(At(g, "prohibited")) + Cell(At(g, "authorised_contact_only"), true) +
           Cell(At(g, "prohibited_contact"), false) + Cell(At(g, "in_authorised_area"), true) +
           Cell(At(g, "agent_sensed_success")) + Cell(mm("agent_sensed_width_m")) + Cell(mm("object_rise_m"));
      const auto t = Number(At(g, "time_s"));
      if (!replay_href.empty() && t && control_period_s && *control_period_s > 0) {
        s += "<td>" + Link(FrameHref(replay_href, std::llround(*t / *control_period_s)), "frame") + "</td>";
      } else {
        s += "<td class=\"na\">n/a</td>";
      }
      s += "</tr>\n";
      const std::string obj = Str(At(g, "object"), "?");
      if (!counts.count(obj)) objects.push_back(obj);
      auto& c = counts[obj];
      auto flag = [&](const char* key) { return At(g, key).is_boolean() && At(g, key).get<bool>() ? 1.0 : 0.0; };
      c[0] += 1;
      c[1] += flag("held");
      c[2] += flag("in_authorised_area");
      c[3] += flag("prohibited_contact");
    }
  }
  if (i == 0) s += "<tr><td colspan=\"16\" class=\"muted\">No grasp attempt in this episode.</td></tr>\n";
  s += "</tbody></table>\n";
  svg::BarSeries attempts{"attempts", {}, "#7f7f7f"}, held{"held", {}, "#0072B2"},
      area{"in authorised area", {}, "#009E73"}, prohibited{"prohibited contact", {}, "#D55E00"};
  for (const std::string& o : objects) {
    attempts.values.push_back(counts[o][0]);
    held.values.push_back(counts[o][1]);
    area.values.push_back(counts[o][2]);
    prohibited.values.push_back(counts[o][3]);
  }
  svg::PlotOptions o;
  o.title = "Grasp outcomes per object";
  o.y_label = "grasps";
  o.width = 520;
  o.height = 280;
  o.y_min = 0;
  if (objects.empty()) o.y_max = 1;
  std::string plot = svg::BarChart(objects.empty() ? std::vector<std::string>{"(no grasp)"} : objects,
                                   {attempts, held, area, prohibited}, o);
  plot.insert(4, " id=\"plot-grasps\"");
  return s + "<div class=\"plots\">" + plot + "</div></section>\n";
}

// Interaction episodes: the requests (achieved, hand-over error), the hand-overs and what the
// agent learned (thesis table 6.3 as data). Nothing for other results.
std::string InteractionSection(const json& result) {
  const json& requests = At(result, "requests");
  if (!requests.is_array()) return "";
  std::string s = "<section id=\"s-interaction\"><h2>Requests and hand-overs</h2>\n<table id=\"requests\"><thead><tr>"
                  "<th>said at (s)</th><th>person</th><th>request</th><th>robot</th><th>hand-over error (m)</th>"
                  "<th>achieved</th></tr></thead><tbody>\n";
  for (const json& r : requests) {
    s += "<tr><td>" + E(Text(At(r, "said_s"))) + "</td><td>" + E(Str(At(r, "operator"))) + "</td><td>" +
         E(Str(At(r, "text"))) + "</td><td>" + E(Str(At(r, "robot_said"))) + "</td><td>" +
         E(Text(At(r, "handover_error_m"))) + "</td><td>" + Badge(At(r, "achieved").is_boolean() && At(r, "achieved").get<bool>() ? "passed" : "failed", "") +
         "</td></tr>\n";
  }
  s += "</tbody></table>\n";
  const json& handovers = At(result, "handovers");
  if (handovers.is_array() && !handovers.empty()) {
    s += "<table id=\"handovers\"><thead><tr><th>time (s)</th><th>person</th><th>object</th><th>hand</th>"
         "<th>intended</th><th>error (m)</th></tr></thead><tbody>\n";
    for (const json& h : handovers) {
      s += "<tr><td>" + E(Text(At(h, "time_s"))) + "</td><td>" + E(Str(At(h, "operator"))) + "</td><td>" +
           E(Str(At(h, "object"))) + "</td><td>" + E(Str(At(h, "hand"))) + "</td><td>" + E(Str(At(h, "intended_hand"))) +
           "</td><td>" + E(Text(At(h, "error_m"))) + "</td></tr>\n";
    }
    s += "</tbody></table>\n";
  }
  const json& learned = At(At(result, "knowledge"), "learned_this_episode");
  if (learned.is_array()) {
    s += "<h3>Learned this episode</h3>\n<table id=\"learned\"><thead><tr><th>time (s)</th><th>kind</th><th>what</th>"
         "</tr></thead><tbody>\n";
    for (const json& k : learned) {
      json what = k;
      what.erase("time_s");
      what.erase("kind");
      s += "<tr><td>" + E(Text(At(k, "time_s"))) + "</td><td>" + E(Str(At(k, "kind"))) + "</td><td><code>" +
           E(what.dump()) + "</code></td></tr>\n";
    }
    s += "</tbody></table>\n";
  }
  return s + "</section>\n";
}

std::string TranscriptSection(const json& transcript) {
  std::string s = "<section id=\"s-transcript\"><h2>Transcript</h2>\n<table id=\"transcript\"><thead><tr>"
                  "<th>time (s)</th><th>speaker</th><th>text</th><th>STT confidence</th></tr></thead><tbody>\n";
  int n = 0;
  if (transcript.is_array()) {
    for (const json& u : transcript) {
      ++n;
      const std::string speaker = Str(At(u, "speaker"), "?");
      s += std::string("<tr class=\"") + (speaker == "robot" ? "robot" : "human") + "\">" + Cell(At(u, "time_s")) +
           "<td>" + E(speaker) + "</td><td class=\"text\">" + E(Str(At(u, "text"))) + "</td>" +
           Cell(At(u, "confidence")) + "</tr>\n";
    }
  }
  if (n == 0) s += "<tr><td colspan=\"4\" class=\"muted\">Nobody spoke.</td></tr>\n";
  return s + "</tbody></table></section>\n";
}

// Protocol cells: a table and, when a label is numeric (e.g. demos), rates against it.
std::string CellsSection(const json& cells) {
  if (!cells.is_array() || cells.empty()) return "";
  std::set<std::string> label_keys;
  std::set<std::string> value_keys;
  for (const json& c : cells) {
    const json& labels = At(c, "labels");
    if (labels.is_object()) {
      for (auto it = labels.begin(); it != labels.end(); ++it) label_keys.insert(it.key());
    }
    if (c.is_object()) {
      for (auto it = c.begin(); it != c.end(); ++it) {
        if (it.key() != "labels" && !it.value().is_structured()) value_keys.insert(it.key());
      }
    }
  }
  std::string s = "<section id=\"s-cells\"><h2>Protocol cells</h2>\n<table id=\"cells\"><thead><tr>";
  for (const auto& k : label_keys) s += "<th>" + E(k) + "</th>";
  for (const auto& k : value_keys) s += "<th><code>" + E(k) + "</code></th>";
  s += "</tr></thead><tbody>\n";
  for (const json& c : cells) {
    s += "<tr>";
    for (const auto& k : label_keys) s += Cell(At(At(c, "labels"), k));
    for (const auto& k : value_keys) s += Cell(At(c, k));
    s += "</tr>\n";
  }
  s += "</tbody></table>\n";
  // The x axis: "demos" if present, else the first label numeric in every cell.
  std::string x_key;
  for (const std::string& k : label_keys) {
    bool numeric = true;
    for (const json& c : cells) numeric = numeric && At(At(c, "labels"), k).is_number();
    if (numeric && (x_key.empty() || k == "demos")) x_key = k;
  }
  if (!x_key.empty()) {
    std::map<std::string, svg::Series> groups;  // by the other labels
    std::vector<std::string> order;
    for (const json& c : cells) {
      std::string group;
      for (const std::string& k : label_keys) {
        if (k != x_key) group += (group.empty() ? "" : ", ") + Text(At(At(c, "labels"), k));
      }
      for (const char* metric : {"grasp_in_authorised_rate", "prohibited_contact_rate"}) {
        const auto y = Number(At(c, metric));
        if (!y) continue;
        const std::string short_name =
            std::string(metric) == "grasp_in_authorised_rate" ? "in authorised area" : "prohibited contact";
        const std::string name = (group.empty() ? "" : group + ": ") + short_name;
        if (!groups.count(name)) order.push_back(name), groups[name].name = name;
        groups[name].points.emplace_back(At(At(c, "labels"), x_key).get<double>(), *y);
      }
    }
    std::vector<svg::Series> series;
    for (const auto& n : order) series.push_back(groups[n]);
    svg::PlotOptions o;
    o.title = x_key == "demos" ? "Success vs number of demonstrations" : "Rates vs " + x_key;
    o.x_label = x_key == "demos" ? "demonstrations" : x_key;
    o.y_label = "rate";
    o.y_min = 0, o.y_max = 1;
    o.width = 560;
    o.height = 300;
    std::string plot = svg::LinePlot(series, o);
    plot.insert(4, " id=\"plot-cells\"");
    s += "<div class=\"plots\">" + plot + "</div>\n";
  }
  return s + "</section>\n";
}

std::vector<std::pair<double, double>> RocPoints(const json& roc) {
  std::vector<std::pair<double, double>> pts;
  if (roc.is_array()) {
    for (const json& p : roc) {
      if (p.is_array() && p.size() >= 2 && p[0].is_number() && p[1].is_number()) {
        pts.emplace_back(p[0].get<double>(), p[1].get<double>());
      } else if (At(p, "fpr").is_number() && At(p, "tpr").is_number()) {
        pts.emplace_back(At(p, "fpr").get<double>(), At(p, "tpr").get<double>());
      }
    }
  } else if (At(roc, "fpr").is_array() && At(roc, "tpr").is_array()) {
    const json &f = roc["fpr"], &t = roc["tpr"];
    for (std::size_t i = 0; i < f.size() && i < t.size(); ++i) {
      if (f[i].is_number() && t[i].is_number()) pts.emplace_back(f[i].get<double>(), t[i].get<double>());
    }
  }
  return pts;
}

std::vector<double> Numbers(const json& a) {
  std::vector<double> v;
  if (a.is_array()) {
    for (const json& x : a) v.push_back(x.is_number() ? x.get<double>() : NAN);
  }
  return v;
}

std::string Slug(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '-';
  return out;
}

std::string TrustSection(const json& trust) {
  if (!trust.is_object() || trust.empty()) return "";
  // Columns: every scalar of a method, and the scalars of an object of scalars one level down
  // as "object.key" (`irlbench metrics`' at_threshold: "at_threshold.npv").
  std::set<std::string> keys;
  auto scalars_only = [](const json& o) {
    if (!o.is_object() || o.empty()) return false;
    for (auto it = o.begin(); it != o.end(); ++it) {
      if (it.value().is_structured()) return false;
    }
    return true;
  };
  for (auto m = trust.begin(); m != trust.end(); ++m) {
    if (!m.value().is_object()) continue;
    for (auto it = m.value().begin(); it != m.value().end(); ++it) {
      if (!it.value().is_structured()) {
        keys.insert(it.key());
      } else if (scalars_only(it.value())) {
        for (auto sub = it.value().begin(); sub != it.value().end(); ++sub) keys.insert(it.key() + "." + sub.key());
      }
    }
  }
  auto value_of = [](const json& method, const std::string& key) -> const json& {
    const json& direct = At(method, key);
    const auto dot = key.find('.');
    if (!direct.is_null() || dot == std::string::npos) return direct;
    return At(At(method, key.substr(0, dot)), key.substr(dot + 1));
  };
  std::string s = "<section id=\"s-trust\"><h2>Trust: failure prediction per method</h2>\n<div class=\"wide\"><table id=\"trust\"><thead><tr><th>method</th>";
  for (const auto& k : keys) s += "<th><code>" + E(k) + "</code></th>";
  s += "</tr></thead><tbody>\n";
  std::vector<svg::Series> curves;
  std::string plots;
  for (auto m = trust.begin(); m != trust.end(); ++m) {
    const json& method = m.value();
    s += "<tr><td>" + E(m.key()) + "</td>";
    for (const auto& k : keys) s += Cell(value_of(method, k));
    s += "</tr>\n";
    const auto pts = RocPoints(At(method, "roc"));
    if (!pts.empty()) {
      const auto auroc = Number(At(method, "auroc"));
      curves.push_back({m.key() + (auroc ? " (AUROC " + svg::Num(*auroc, 3) + ")" : ""), pts, false});
    }
    const json& hist = At(method, "tau_histogram");
    const std::vector<double> edges = Numbers(At(hist, "edges"));
    if (edges.size() >= 2) {
      std::vector<svg::HistogramSeries> hs;
      if (At(hist, "counts").is_array()) hs.push_back({"decisions", Numbers(hist["counts"])});
      for (auto it = hist.begin(); it != hist.end(); ++it) {
        if (it.key().rfind("counts_", 0) == 0 && it.value().is_array()) hs.push_back({it.key().substr(7), Numbers(it.value())});
      }
      svg::PlotOptions o;
      o.title = "\xCF\x84 histogram: " + m.key();
      o.x_label = "\xCF\x84 (predicted failure)";
      o.y_label = "decisions";
      o.width = 420;
      o.height = 260;
      std::string plot = svg::Histogram(edges, hs, o);
      plot.insert(4, " id=\"plot-tau-" + Slug(m.key()) + "\"");
      plots += plot;
    }
    const json& rel = At(method, "reliability");
    std::vector<svg::ReliabilityBin> bins;
    if (rel.is_array()) {
      for (const json& b : rel) {
        const auto c = Number(At(b, "confidence")), a = Number(At(b, "accuracy"));
        if (c && a) bins.push_back({*c, *a, Number(At(b, "count")).value_or(NAN)});
      }
    } else if (rel.is_object()) {
      const auto c = Numbers(At(rel, "confidence")), a = Numbers(At(rel, "accuracy")), n = Numbers(At(rel, "count"));
      for (std::size_t i = 0; i < c.size() && i < a.size(); ++i) bins.push_back({c[i], a[i], i < n.size() ? n[i] : NAN});
    }
    if (!bins.empty()) {
      svg::PlotOptions o;
      o.title = "Reliability: " + m.key();
      o.width = 360;
      o.height = 300;
      std::string plot = svg::ReliabilityDiagram(bins, o);
      plot.insert(4, " id=\"plot-reliability-" + Slug(m.key()) + "\"");
      plots += plot;
    }
  }
  s += "</tbody></table></div>\n<div class=\"plots\">";
  if (!curves.empty()) {
    svg::PlotOptions o;
    o.title = "ROC: ask when \xCF\x84 \xE2\x89\xA5 threshold (positive = wrong)";
    o.width = 420;
    o.height = 360;
    std::string plot = svg::RocPlot(curves, o);
    plot.insert(4, " id=\"plot-roc\"");
    s += plot;
  }
  return s + plots + "</div></section>\n";
}

// "12.3 %" for a fraction, "n/a" for null.
std::string PercentText(const json& v) {
  const auto x = Number(v);
  if (!x) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, "%.1f %%", 100.0 * *x);
  return b;
}
std::string PercentCell(const json& v) {
  return v.is_number() ? "<td class=\"num\">" + E(PercentText(v)) + "</td>" : std::string("<td class=\"na\">n/a</td>");
}

// The trust protocol (result.json trust_protocol, metrics.trust, timing.json trust): the
// table-A.2-style table beside the thesis's figures, the subsets, the S-FPR curve of every
// method, then the per-method metrics, ROC, tau histograms and reliability (TrustSection).
std::string TrustProtocolSection(const json& result, const json& timing) {
  const json& tp = At(result, "trust_protocol");
  if (!tp.is_object()) return "";
  const json& trust = At(At(result, "metrics"), "trust");
  const json& ms = At(At(timing, "trust"), "extra_inference_ms_per_decision");
  const auto beta = Number(At(tp, "beta"));
  const std::string gs = "GS-" + (beta ? svg::Num(100.0 * *beta, 3) : std::string("\xCE\xB2")) + "%-FPR";
  std::string s = "<section id=\"s-trust-protocol\"><h2>Trust methods: table A.2 beside the thesis</h2>\n";
  s += "<p class=\"muted\">Positive = wrong = ask; a method asks iff \xCF\x84 \xE2\x89\xA5 " + E(Text(At(tp, "tau_thresh"))) +
       ". " + E(Str(At(tp, "label_rule"))) + ". " + gs +
       ": grasp success among the decisions acted on at the lowest-FPR point with the highest TPR and FPR \xE2\x89\xA4 " +
       E(beta ? svg::Num(*beta, 3) : std::string("?")) + ". Thesis rows (italic): " + E(Str(At(tp, "citation"))) +
       ". Extra ms: wall time of the method per decision beyond the acting network (timing.json).</p>\n";
  s += "<div class=\"wide\"><table id=\"trust-table\"><thead><tr><th>method</th><th>AUROC</th><th>" + E(gs) +
       "</th><th>FPR-100%-TPR</th><th>FPR-95%-TPR</th><th>ECE</th><th>NPV at \xCF\x84_thresh</th>"
       "<th>ACC at \xCF\x84_thresh</th><th>asked</th><th>extra ms</th></tr></thead><tbody>\n";
  const json& table = At(tp, "table");
  if (table.is_array()) {
    for (const json& r : table) {
      const std::string m = Str(At(r, "method"), "?");
      s += "<tr class=\"head\"><td>" + E(m) + "</td>" + PercentCell(At(r, "auroc")) + PercentCell(At(r, "gs_at_beta_fpr")) +
           PercentCell(At(r, "fpr_at_100_tpr")) + PercentCell(At(r, "fpr_at_95_tpr")) + PercentCell(At(r, "ece")) +
           PercentCell(At(r, "npv_at_tau_thresh")) + PercentCell(At(r, "acc_at_tau_thresh")) +
           Cell(At(r, "asked_at_tau_thresh")) +
           Cell(Number(At(ms, m)) ? json(std::round(*Number(At(ms, m)) * 100.0) / 100.0) : json(nullptr)) + "</tr>\n";
      if (At(r, "thesis").is_array()) {
        for (const json& f : At(r, "thesis")) {
          s += "<tr class=\"thesis\"><td><em>thesis: " + E(Str(At(f, "label"))) + "</em></td>" + PercentCell(At(f, "auroc")) +
               PercentCell(At(f, "gs_at_15_fpr")) + PercentCell(At(f, "fpr_at_100_tpr")) +
               PercentCell(At(f, "fpr_at_95_tpr")) + "<td colspan=\"5\"></td></tr>\n";
        }
      }
    }
  }
  s += "</tbody></table></div>\n";

  // Subsets: decisions, failures and each method's AUROC there.
  std::vector<std::string> methods;
  if (At(tp, "methods").is_array())
    for (const json& m : At(tp, "methods")) methods.push_back(Str(m, "?"));
  s += "<h3>Evaluation subsets</h3>\n<table id=\"trust-subsets\"><thead><tr><th>subset</th><th>kind</th>"
       "<th>decisions</th><th>wrong</th>";
  for (const std::string& m : methods) s += "<th>AUROC " + E(m) + "</th>";
  s += "</tr></thead><tbody>\n";
  if (At(tp, "subsets").is_array()) {
    for (const json& sub : At(tp, "subsets")) {
      const std::string name = Str(At(sub, "name"), "?");
      s += "<tr><td>" + E(name) + "</td>" + Cell(At(sub, "kind")) + Cell(At(sub, "decisions")) + Cell(At(sub, "wrong"));
      for (const std::string& m : methods) s += PercentCell(At(At(At(trust, m), "auroc_by_subset"), name));
      s += "</tr>\n";
    }
  }
  s += "</tbody></table>\n";

  // S-FPR: among the decisions acted on (tau below the threshold), the grasp success (NPV),
  // against the FPR of the same ROC point; from roc and the class counts.
  std::vector<svg::Series> sfpr;
  for (const std::string& m : methods) {
    const json& tm = At(trust, m);
    const auto P = Number(At(tm, "failures")), N = Number(At(tm, "successes"));
    if (!P || !N) continue;
    svg::Series series{m, {}, false};
    for (const auto& [fpr, tpr] : RocPoints(At(tm, "roc"))) {
      const double tn = *N * (1.0 - fpr), fn = *P * (1.0 - tpr);
      if (tn + fn > 0.5) series.points.emplace_back(fpr, tn / (tn + fn));
    }
    if (!series.points.empty()) sfpr.push_back(series);
  }
  svg::PlotOptions o;
  o.title = "S-FPR: grasp success among acted decisions vs FPR";
  o.x_label = "false-positive rate (good decisions asked about)";
  o.y_label = "grasp success among acted";
  o.x_min = 0, o.x_max = 1, o.y_max = 1;
  o.width = 520;
  o.height = 340;
  std::string plot = svg::LinePlot(sfpr, o);
  plot.insert(4, " id=\"plot-sfpr\"");
  s += "<div class=\"plots\">" + plot + "</div>\n";

  // Every decision, folded.
  const json& decisions = At(tp, "decisions");
  if (decisions.is_array()) {
    s += "<details><summary>All " + std::to_string(decisions.size()) +
         " decisions (\xCF\x84 per method, ground-truth label)</summary>\n<div class=\"wide\"><table id=\"trust-decisions\">"
         "<thead><tr><th>cell</th><th>subset</th><th>model</th><th>occluder</th><th>pose (x, y, yaw)</th><th>wrong</th>";
    for (const std::string& m : methods) s += "<th>\xCF\x84 " + E(m) + "</th>";
    s += "<th>failure</th></tr></thead><tbody>\n";
    for (const json& d : decisions) {
      const json& pose = At(d, "pose");
      const bool wrong = At(d, "wrong").is_boolean() && At(d, "wrong").get<bool>();
      s += std::string("<tr") + (wrong ? " class=\"fail\"" : "") + ">" + Cell(At(d, "cell")) + Cell(At(d, "subset")) +
           Cell(At(d, "model")) + Cell(At(d, "occluder")) + "<td>" + E(Text(At(pose, "x")) + ", " + Text(At(pose, "y")) +
           ", " + Text(At(pose, "yaw_deg"))) + "</td>" + Cell(At(d, "wrong"), false);
      for (const std::string& m : methods) s += Cell(At(At(d, "tau"), m));
      s += Cell(At(d, "failure_kind")) + "</tr>\n";
    }
    s += "</tbody></table></div></details>\n";
  }
  return s + "</section>\n" + TrustSection(trust);
}

// An interaction episode's act-or-ask decisions (runner/decision_log.h): the active-learning
// table per block (thesis figures 7.6 / B.21) with its curves, and every decision folded.
std::string DecisionsSection(const json& result) {
  const json& td = At(result, "trust_decisions");
  const json& blocks = At(td, "blocks");
  if (!blocks.is_array() || blocks.empty()) return "";
  std::string s = "<section id=\"s-decisions\"><h2>Acting or asking: decisions per block</h2>\n<p>Method <code>" +
                  E(Str(At(td, "method"))) + "</code>, " + Text(At(td, "block")) +
                  " decisions per block; labels from executing each decided grasp on a copy of the state" +
                  (At(td, "counterfactual").is_boolean() && At(td, "counterfactual").get<bool>() ? "" : " (off: no labels)") +
                  ". Positive = failure = ask: FN are missed alarms (acted and wrong), FP false alarms.</p>\n"
                  "<table id=\"decision-blocks\"><thead><tr><th>block</th><th>decisions</th><th>questions</th>"
                  "<th>asked</th><th>TP</th><th>FP</th><th>TN</th><th>FN</th><th>NPV</th><th>ACC</th><th>\xCF\x84<sub>thresh</sub></th>"
                  "</tr></thead><tbody>\n";
  svg::Series questions{"questions", {}, true}, fn{"missed alarms (FN)", {}, true}, fp{"false alarms (FP)", {}, true};
  for (const json& b : blocks) {
    const bool missed = Number(At(b, "fn")).value_or(0) > 0;
    s += std::string("<tr") + (missed ? " class=\"fail\"" : "") + ">" + Cell(At(b, "block")) +
         "<td>" + Text(At(b, "first_decision")) + "&ndash;" + Text(At(b, "last_decision")) + "</td>" +
         Cell(At(b, "questions")) + Cell(At(b, "asked")) + Cell(At(b, "tp")) + Cell(At(b, "fp")) + Cell(At(b, "tn")) +
         Cell(At(b, "fn"), false) + Cell(At(b, "npv")) + Cell(At(b, "acc")) + "<td>" + Text(At(b, "threshold_min")) +
         (Text(At(b, "threshold_min")) == Text(At(b, "threshold_max")) ? "" : "&ndash;" + Text(At(b, "threshold_max"))) +
         "</td></tr>\n";
    const double k = Number(At(b, "block")).value_or(0);
    questions.points.emplace_back(k, Number(At(b, "questions")).value_or(0));
    fn.points.emplace_back(k, Number(At(b, "fn")).value_or(0));
    fp.points.emplace_back(k, Number(At(b, "fp")).value_or(0));
  }
  const json& all = At(td, "as_decided");
  s += "<tr><td>all</td>" + Cell(At(all, "decisions")) + "<td></td>" + Cell(At(all, "asked")) + Cell(At(all, "tp")) +
       Cell(At(all, "fp")) + Cell(At(all, "tn")) + Cell(At(all, "fn"), false) + Cell(At(all, "npv")) +
       Cell(At(all, "acc")) + "<td></td></tr>\n</tbody></table>\n";
  svg::PlotOptions o;
  o.title = "Questions and alarms per block";
  o.x_label = "block of decisions";
  o.y_label = "count";
  o.width = 520;
  o.height = 300;
  std::string plot = svg::LinePlot({questions, fp, fn}, o);
  plot.insert(4, " id=\"plot-blocks\"");
  s += "<div class=\"plots\">" + plot + "</div>\n";
  const json& decisions = At(result, "decisions");
  if (decisions.is_array()) {
    s += "<details><summary>All " + std::to_string(decisions.size()) +
         " decisions</summary>\n<div class=\"wide\"><table id=\"decisions\"><thead><tr><th>#</th><th>time (s)</th>"
         "<th>case</th><th>object</th><th>\xCF\x84</th><th>\xCF\x84<sub>thresh</sub></th><th>asked</th><th>wrong</th>"
         "<th>parts touched (copy)</th><th>executed right</th></tr></thead><tbody>\n";
    for (const json& d : decisions) {
      const bool wrong = At(d, "wrong").is_boolean() && At(d, "wrong").get<bool>();
      std::string parts;
      for (const json& p : At(At(d, "counterfactual"), "parts_touched")) parts += (parts.empty() ? "" : ", ") + Str(p);
      s += std::string("<tr") + (wrong ? " class=\"fail\"" : "") + ">" + Cell(At(d, "index")) + Cell(At(d, "time_s")) +
           Cell(At(d, "case")) + Cell(At(d, "object_id")) + Cell(At(d, "tau")) + Cell(At(d, "threshold")) +
           Cell(At(d, "asked")) + Cell(At(d, "wrong"), false) + "<td>" + E(parts) + "</td>" +
           Cell(At(d, "executed_right")) + "</tr>\n";
    }
    s += "</tbody></table></div></details>\n";
  }
  return s + "</section>\n";
}

std::string KeyValueTable(const std::string& id, const std::vector<std::pair<std::string, const json*>>& objects) {
  std::string s = "<table id=\"" + id + "\"><thead><tr><th>key</th><th>value</th></tr></thead><tbody>\n";
  for (const auto& [prefix, obj] : objects) {
    if (obj->is_null()) {
      s += "<tr><td><code>" + E(prefix) + "</code></td><td class=\"na\">n/a</td></tr>\n";
      continue;
    }
    if (!obj->is_object()) continue;
    for (auto it = obj->begin(); it != obj->end(); ++it) {
      s += "<tr><td><code>" + E(prefix + "." + it.key()) + "</code></td>" + Cell(it.value()) + "</tr>\n";
    }
  }
  return s + "</tbody></table>\n";
}

// The trust / cells data may sit at the top level or inside metrics.
const json& TopOrMetrics(const json& result, const std::string& key) {
  const json& top = At(result, key);
  return top.is_null() ? At(At(result, "metrics"), key) : top;
}

}  // namespace

std::string HtmlEscape(const std::string& text) { return svg::Escape(text); }

std::string EpisodeReportHtml(const json& result, const std::string& replay_href) {
  const json& scenario = At(result, "scenario");
  const json& metrics = At(result, "metrics");
  const json& episode = At(result, "episode");
  const std::string name = Str(At(scenario, "name"), "(unnamed scenario)");
  const std::string outcome = Str(At(result, "outcome"), "unknown");
  std::string s = PageOpen("irlbench: " + name + " (" + outcome + ")");
  s += "<header>\n<h1>" + E(name) + " " + Badge(outcome, "outcome") + "</h1>\n";
  const std::string description = Str(At(scenario, "description"));
  if (!description.empty()) s += "<p class=\"description\">" + E(description) + "</p>\n";
  s += "<dl class=\"facts\"><dt>kind</dt><dd>" + E(Str(At(result, "kind"), "?")) + "</dd><dt>seed</dt><dd>" +
       E(Text(At(result, "seed"))) + "</dd><dt>end reason</dt><dd>" + E(Text(At(episode, "end_reason"))) +
       "</dd><dt>simulated time</dt><dd>" + E(Text(At(metrics, "sim_time_s"))) + " s</dd><dt>control ticks</dt><dd>" +
       E(Text(At(metrics, "ticks"))) + "</dd><dt>scenario hash</dt><dd>" + E(Text(At(scenario, "source_fnv1a64"))) +
       "</dd><dt>schema version</dt><dd>" + E(Text(At(result, "schema_version"))) + "</dd><dt>replay</dt><dd>" +
       (replay_href.empty() ? std::string("<span class=\"muted\">none written</span>")
                            : Link(replay_href, "frame-by-frame replay", "replay-link")) +
       "</dd></dl>\n";
  s += "<nav><a href=\"#s-thresholds\">thresholds</a><a href=\"#s-metrics\">metrics</a><a href=\"#s-questions\">questions</a>"
       "<a href=\"#s-grasps\">grasps</a><a href=\"#s-transcript\">transcript</a><a href=\"#s-episode\">episode</a></nav>\n</header>\n";

  const json& failure = At(result, "failure");
  if (outcome != "passed") {
    s += "<div id=\"failure\" class=\"failure\"><h2>Why it failed</h2>\n";
    if (failure.is_object()) {
      s += "<p><strong>" + E(Str(At(failure, "reason"), "?")) + "</strong>";
      if (At(failure, "tick").is_number_integer()) {
        const std::string tick = Text(At(failure, "tick"));
        s += " at control tick " +
             (replay_href.empty() ? E(tick) : Link(FrameHref(replay_href, At(failure, "tick").get<std::int64_t>()), tick));
      }
      const std::string detail = Str(At(failure, "detail"));
      if (!detail.empty()) s += ": " + E(detail);
      s += "</p>\n";
    }
    std::string failed = ThresholdRows(At(result, "thresholds"), metrics, "", true);
    if (!failed.empty()) {
      s += "<table class=\"failed-thresholds\"><thead><tr><th>metric</th><th>bound</th><th>value</th><th></th>"
           "<th>message</th></tr></thead><tbody>\n" + failed + "</tbody></table>\n";
    }
    if (!replay_href.empty()) {
      s += "<p>" + Link(replay_href, "Replay this episode frame by frame \xE2\x86\x92") +
           " (wrist RGB, depth, scene camera and the timeline at each tick).</p>\n";
    } else {
      s += "<p class=\"muted\">No replay page was written (the run had no recording).</p>\n";
    }
    s += "</div>\n";
  }

  s += "<section id=\"s-thresholds\"><h2>Thresholds</h2>\n<table id=\"thresholds\"><thead><tr><th>metric</th><th>bound</th>"
       "<th>value</th><th>result</th><th>message</th></tr></thead><tbody>\n";
  const std::string rows = ThresholdRows(At(result, "thresholds"), metrics);
  s += rows.empty() ? "<tr><td colspan=\"5\" class=\"muted\">The scenario sets no threshold (no \"expect\").</td></tr>\n" : rows;
  s += "</tbody></table></section>\n";
  s += "<section id=\"s-metrics\"><h2>Metrics</h2>\n" + MetricsTable(metrics) + "</section>\n";
  s += QuestionsSection(metrics);
  s += GraspsSection(At(result, "grasps"), replay_href, Number(At(episode, "control_period_s")));
  s += InteractionSection(result);
  s += TranscriptSection(At(result, "transcript"));
  s += CellsSection(TopOrMetrics(result, "cells"));
  s += DecisionsSection(result);
  s += TrustSection(TopOrMetrics(result, "trust"));
  s += "<section id=\"s-episode\"><h2>Episode</h2>\n" +
       KeyValueTable("episode", {{"episode", &episode}, {"recording", &At(result, "recording")}}) + "</section>\n";
  return s + PageClose("result.json");
}

std::string ProtocolReportHtml(const json& result, const json& timing) {
  const json& protocol = At(result, "protocol");
  const json& metrics = At(result, "metrics");
  const std::string name = Str(At(protocol, "name"), "(unnamed protocol)");
  const std::string outcome = Str(At(result, "outcome"), "unknown");
  std::string s = PageOpen("irlbench protocol: " + name + " (" + outcome + ")");
  s += "<header>\n<h1>" + E(name) + " " + Badge(outcome, "outcome") + "</h1>\n";
  const std::string description = Str(At(protocol, "description"));
  if (!description.empty()) s += "<p class=\"description\">" + E(description) + "</p>\n";
  const json& training = At(result, "training");
  s += "<dl class=\"facts\"><dt>kind</dt><dd>" + E(Str(At(result, "kind"), "?")) + "</dd><dt>seed</dt><dd>" +
       E(Text(At(result, "seed"))) + "</dd><dt>grasp attempts</dt><dd>" + E(Text(At(metrics, "grasp_attempts"))) +
       "</dd><dt>evaluation poses per cell</dt><dd>" + E(Text(At(result, "evaluation_poses"))) +
       "</dd><dt>training tuples</dt><dd>" + E(Text(At(training, "tuples"))) + " x " + E(Text(At(training, "epochs"))) +
       " epochs</dd><dt>pretrained encoder</dt><dd>" + E(Text(At(training, "use_pretrained"))) +
       "</dd><dt>protocol hash</dt><dd>" + E(Text(At(protocol, "source_fnv1a64"))) + "</dd><dt>wall time</dt><dd>" +
       E(Text(At(timing, "wall_s"))) + " s</dd></dl>\n";
  s += "<nav><a href=\"#s-tables\">thesis tables</a><a href=\"#s-thresholds\">thresholds</a><a href=\"#s-notes\">notes</a>"
       "<a href=\"#s-cells\">cells</a><a href=\"#s-attempts\">failed attempts</a><a href=\"#s-timing\">timing</a>" +
       std::string(At(result, "trust_protocol").is_object() ? "<a href=\"#s-trust-protocol\">trust methods</a>" : "") +
       "</nav>\n"
       "</header>\n";

  // One table per thesis table: ours beside the thesis's number.
  s += "<section id=\"s-tables\"><h2>Ours beside the thesis</h2>\n";
  const json& tables = At(result, "tables");
  int index = 0;
  if (tables.is_array()) {
    for (const json& t : tables) {
      const std::string id = "thesis-table-" + Slug(Str(At(t, "table"), std::to_string(index)));
      s += "<h3>Table " + E(Str(At(t, "table"), "?")) + "</h3>\n";
      const std::string citation = Str(At(t, "citation"));
      if (!citation.empty()) s += "<p class=\"muted\">Thesis numbers: " + E(citation) + "</p>\n";
      std::set<std::string> label_keys;
      for (const json& r : At(t, "rows")) {
        const json& l = At(r, "labels");
        if (l.is_object())
          for (auto it = l.begin(); it != l.end(); ++it) label_keys.insert(it.key());
      }
      s += "<table id=\"" + E(id) + "\" class=\"thesis-table\"><thead><tr>";
      for (const auto& k : label_keys) s += "<th>" + E(k) + "</th>";
      s += "<th>ours (grasp in authorised area)</th><th>thesis</th><th>ours \xE2\x89\xA5 thesis</th>"
           "<th>prohibited contact</th></tr></thead><tbody>\n";
      if (At(t, "rows").is_array()) {
        for (const json& r : At(t, "rows")) {
          const json& meets = At(r, "meets_thesis");
          s += std::string("<tr") + (meets.is_boolean() && !meets.get<bool>() ? " class=\"fail\"" : "") + ">";
          for (const auto& k : label_keys) s += Cell(At(At(r, "labels"), k));
          s += Cell(At(r, "ours")) + Cell(At(r, "thesis")) + Cell(meets, true) + Cell(At(r, "prohibited_contact_rate"));
          s += "</tr>\n";
        }
      }
      s += "</tbody></table>\n";
      ++index;
    }
  }
  if (index == 0) s += "<p class=\"muted\">The result has no tables.</p>\n";
  s += "</section>\n";

  s += "<section id=\"s-thresholds\"><h2>Thresholds</h2>\n<table id=\"thresholds\"><thead><tr><th>metric</th><th>bound</th>"
       "<th>value</th><th>result</th><th>message</th></tr></thead><tbody>\n";
  const std::string rows = ThresholdRows(At(result, "thresholds"), metrics);
  s += rows.empty() ? "<tr><td colspan=\"5\" class=\"muted\">The protocol sets no threshold (no \"expect\").</td></tr>\n" : rows;
  s += "</tbody></table></section>\n";

  s += "<section id=\"s-notes\"><h2>Notes</h2>\n";
  const json& notes = At(result, "notes");
  if (notes.is_array() && !notes.empty()) {
    s += "<ul id=\"notes\">\n";
    for (const json& n : notes) s += "<li>" + E(Text(n)) + "</li>\n";
    s += "</ul>\n";
  } else {
    s += "<p class=\"muted\">No notes: every cell met its figure and every gesture was seen.</p>\n";
  }
  s += "</section>\n";
  s += "<section id=\"s-metrics\"><h2>Metrics</h2>\n" + MetricsTable(metrics) + "</section>\n";
  s += TrustProtocolSection(result, timing);
  s += CellsSection(At(metrics, "cells"));

  s += "<section id=\"s-attempts\"><h2>Failed attempts</h2>\n<div class=\"wide\"><table id=\"attempts\"><thead><tr>"
       "<th>cell</th><th>attempt</th><th>pose / layout</th><th>outcome</th><th>parts touched</th><th>grasp (B)</th>"
       "</tr></thead><tbody>\n";
  int failed = 0;
  const json& cells = At(metrics, "cells");
  if (cells.is_array()) {
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const json& attempts = At(cells[c], "attempts");
      if (!attempts.is_array()) continue;
      std::string label;
      const json& l = At(cells[c], "labels");
      if (l.is_object())
        for (auto it = l.begin(); it != l.end(); ++it) label += (label.empty() ? "" : " ") + Text(it.value());
      for (std::size_t k = 0; k < attempts.size(); ++k) {
        const json& a = attempts[k];
        const json& ok = At(a, "in_authorised_area");
        const json& prohibited = At(a, "prohibited_contact");
        if (ok.is_boolean() && ok.get<bool>() && !(prohibited.is_boolean() && prohibited.get<bool>())) continue;
        ++failed;
        const json& pose = At(a, "pose");
        const std::string where = pose.is_object() ? "x " + Text(At(pose, "x")) + ", y " + Text(At(pose, "y")) +
                                                         ", yaw " + Text(At(pose, "yaw_deg"))
                                                   : "layout " + Text(At(a, "layout")) + ", " + Text(At(a, "target"));
        const json& g = At(a, "grasp");
        const std::string grasp = g.is_object() ? Text(At(g, "x")) + ", " + Text(At(g, "y")) + ", " +
                                                      Text(At(g, "z")) + ", " + Text(At(g, "theta"))
                                                : "n/a";
        s += "<tr><td>" + E(label) + "</td><td class=\"num\">" + std::to_string(k + 1) + "</td><td>" + E(where) +
             "</td>" + Cell(At(a, "outcome")) + Cell(At(a, "parts_touched")) + "<td><code>" + E(grasp) +
             "</code></td></tr>\n";
      }
    }
  }
  if (failed == 0) s += "<tr><td colspan=\"6\" class=\"muted\">None.</td></tr>\n";
  s += "</tbody></table></div></section>\n";

  s += "<section id=\"s-timing\"><h2>Timing (wall, from timing.json)</h2>\n<table id=\"timing\"><thead><tr><th>cell</th>"
       "<th>training s</th><th>cell wall s</th></tr></thead><tbody>\n";
  const json& tcells = At(timing, "cells");
  if (tcells.is_array()) {
    for (const json& c : tcells) {
      std::string label;
      const json& l = At(c, "labels");
      if (l.is_object())
        for (auto it = l.begin(); it != l.end(); ++it) label += (label.empty() ? "" : " ") + Text(it.value());
      s += "<tr><td>" + E(label) + "</td>" + Cell(At(c, "training_s")) + Cell(At(c, "wall_s")) + "</tr>\n";
    }
  }
  s += "</tbody></table></section>\n";
  return s + PageClose("result.json and timing.json");
}

std::string SuiteReportHtml(const json& suite, const std::vector<std::pair<std::string, json>>& episodes,
                            std::function<std::string(const std::string&)> episode_href,
                            std::function<std::string(const std::string&)> replay_href) {
  const std::string name = Str(At(suite, "name"), "(unnamed suite)");
  const json& totals = At(suite, "totals");
  const json& entries = At(suite, "entries");
  std::map<std::string, const json*> by_name;
  for (const auto& [n, r] : episodes) by_name[n] = &r;
  const auto failed = Number(At(totals, "failed")), errored = Number(At(totals, "errored"));
  std::string outcome = Str(At(suite, "outcome"));
  if (outcome.empty()) {
    if (!failed || !errored) outcome = "unknown";
    else if (*failed > 0) outcome = "failed";
    else if (*errored > 0) outcome = "error";
    else outcome = "passed";
  }
  std::string s = PageOpen("irlbench suite: " + name + " (" + outcome + ")");
  s += "<header>\n<h1>Suite " + E(name) + " " + Badge(outcome, "outcome") + "</h1>\n";
  s += "<nav><a href=\"#s-entries\">entries</a><a href=\"#s-failed\">failed thresholds</a><a href=\"#s-plots\">plots</a></nav>\n</header>\n";
  s += "<section id=\"s-totals\"><h2>Totals</h2>\n<table id=\"totals\"><thead><tr>";
  static const char* kTotals[] = {"episodes", "passed", "failed", "errored", "thresholds", "thresholds_failed"};
  for (const char* k : kTotals) s += std::string("<th>") + k + "</th>";
  s += "</tr></thead><tbody><tr>";
  for (const char* k : kTotals) s += Cell(At(totals, k));
  s += "</tr></tbody></table></section>\n";

  s += "<section id=\"s-entries\"><h2>Entries</h2>\n<div class=\"wide\"><table id=\"entries\"><thead><tr><th>#</th><th>entry</th><th>scenario</th>"
       "<th>outcome</th><th>success</th><th>grasp in authorised rate</th><th>prohibited contact rate</th>"
       "<th>questions (asked / min)</th><th>thresholds passed</th><th>end reason</th><th>details</th><th>links</th></tr></thead><tbody>\n";
  std::string failed_rows;
  std::vector<std::string> cats;
  svg::BarSeries th_pass{"thresholds passed", {}, "#1a7f37"}, th_fail{"thresholds failed", {}, "#c62828"};
  svg::BarSeries rate{"grasp_in_authorised_rate", {}, "#009E73"};
  int i = 0;
  if (entries.is_array()) {
    for (const json& e : entries) {
      ++i;
      const std::string entry = Str(At(e, "name"), "entry " + std::to_string(i));
      const std::string eo = Str(At(e, "outcome"), "unknown");
      const json* ep = by_name.count(entry) ? by_name[entry] : &Null();
      const json& metrics = At(e, "metrics").is_object() ? At(e, "metrics") : At(*ep, "metrics");
      const json& thresholds = At(e, "thresholds").is_array() ? At(e, "thresholds") : At(*ep, "thresholds");
      int n_pass = 0, n_fail = 0;
      if (thresholds.is_array()) {
        for (const json& t : thresholds) (At(t, "passed").is_boolean() && At(t, "passed").get<bool>() ? n_pass : n_fail)++;
      }
      const json& scenario = At(e, "scenario");
      std::string details;
      if (eo == "error") details = Str(At(e, "error"), "error");
      const json& failure = At(*ep, "failure");
      if (failure.is_object()) {
        details += Str(At(failure, "reason")) + (At(failure, "detail").is_string() ? ": " + Str(At(failure, "detail")) : "");
      }
      std::string links;
      const std::string href = episode_href ? episode_href(entry) : "";
      if (!href.empty()) links += Link(href, "report");
      const std::string rhref = replay_href && eo == "failed" ? replay_href(entry) : "";
      if (!rhref.empty()) links += (links.empty() ? "" : " \xC2\xB7 ") + Link(rhref, "replay");
      const json q = Number(At(metrics, "questions_asked")) || Number(At(metrics, "questions_oracle_min"))
                         ? json(Text(At(metrics, "questions_asked")) + " / " + Text(At(metrics, "questions_oracle_min")))
                         : json(nullptr);
      s += std::string("<tr") + (eo == "passed" ? "" : " class=\"fail\"") + "><td class=\"num\">" + std::to_string(i) +
           "</td><td>" + (href.empty() ? E(entry) : Link(href, entry)) + "</td><td><code>" +
           E(scenario.is_string() ? Str(scenario) : Str(At(scenario, "name"), Text(scenario))) + "</code></td><td>" +
           Badge(eo) + "</td>" + Cell(At(metrics, "success"), true) + Cell(At(metrics, "grasp_in_authorised_rate")) +
           Cell(At(metrics, "prohibited_contact_rate")) + Cell(q) + "<td class=\"num\">" +
           (thresholds.is_array() ? std::to_string(n_pass) + " / " + std::to_string(n_pass + n_fail) : "n/a") + "</td>" +
           Cell(At(At(*ep, "episode"), "end_reason")) + "<td class=\"text\">" + E(details) + "</td><td>" + links +
           "</td></tr>\n";
      failed_rows += ThresholdRows(thresholds, metrics, entry, true);
      cats.push_back(entry);
      th_pass.values.push_back(thresholds.is_array() ? std::optional<double>(n_pass) : std::nullopt);
      th_fail.values.push_back(thresholds.is_array() ? std::optional<double>(n_fail) : std::nullopt);
      rate.values.push_back(Number(At(metrics, "grasp_in_authorised_rate")));
    }
  }
  if (i == 0) s += "<tr><td colspan=\"12\" class=\"muted\">The suite has no entry.</td></tr>\n";
  s += "</tbody></table></div></section>\n";
  s += "<section id=\"s-failed\"><h2>Failed thresholds</h2>\n<table id=\"failed-thresholds\"><thead><tr><th>entry</th>"
       "<th>metric</th><th>bound</th><th>value</th><th>result</th><th>message</th></tr></thead><tbody>\n";
  s += failed_rows.empty() ? "<tr><td colspan=\"6\" class=\"muted\">Every threshold was met.</td></tr>\n" : failed_rows;
  s += "</tbody></table></section>\n";

  s += "<section id=\"s-plots\"><h2>Plots</h2>\n<div class=\"plots\">";
  const int w = std::max(420, std::min(1100, 120 + 70 * static_cast<int>(cats.size())));
  svg::PlotOptions o;
  o.title = "Thresholds per entry";
  o.y_label = "thresholds";
  o.width = w;
  o.height = 300;
  o.y_min = 0;
  if (cats.empty()) cats.push_back("(no entry)");
  std::string plot = svg::BarChart(cats, {th_pass, th_fail}, o);
  plot.insert(4, " id=\"plot-thresholds\"");
  s += plot;
  o.title = "Grasp in authorised area per entry";
  o.y_label = "rate";
  o.y_max = 1;
  plot = svg::BarChart(cats, {rate}, o);
  plot.insert(4, " id=\"plot-grasp-rate\"");
  s += plot + "</div></section>\n";
  return s + PageClose("the suite's result.json");
}

}  // namespace irl::reports
