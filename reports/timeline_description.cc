#include "reports/timeline_description.h"

#include <set>

#include "reports/svg_plot.h"

namespace irl::reports {
namespace {

using nlohmann::json;

std::string Quote(const json& j, std::size_t max_chars = 100) {
  std::string t = j.is_string() ? j.get<std::string>() : j.dump();
  if (t.size() > max_chars) t = t.substr(0, max_chars - 3) + "...";
  return "\"" + t + "\"";
}

std::string StrOf(const json& j, const char* key, const std::string& fallback = "?") {
  if (!j.is_object()) return fallback;
  const auto it = j.find(key);
  if (it == j.end()) return fallback;
  return it->is_string() ? it->get<std::string>() : it->dump();
}

bool Flag(const json& j, const char* key) {
  if (!j.is_object()) return false;
  const auto it = j.find(key);
  return it != j.end() && it->is_boolean() && it->get<bool>();
}

std::string Parts(const json& j, const char* key) {
  std::string s;
  if (j.is_object() && j.contains(key) && j[key].is_array()) {
    for (const json& p : j[key]) s += (s.empty() ? "" : ", ") + (p.is_string() ? p.get<std::string>() : p.dump());
  }
  return "[" + s + "]";
}

std::string Speech(const json& s, bool heard) {
  std::string conf;
  if (s.is_object() && s.contains("confidence") && s["confidence"].is_number()) {
    conf = " (confidence " + svg::Num(s["confidence"].get<double>(), 3) + ")";
  }
  return (heard ? "agent heard " : "") + StrOf(s, "speaker") + (heard ? conf + ": " : " said: ") +
         Quote(s.is_object() && s.contains("text") ? s["text"] : json(""));
}

}  // namespace

json ParseTimelineEntry(const std::string& text) {
  json j = json::parse(text, nullptr, false);
  return j.is_discarded() ? json{{"unparsed", text}} : j;
}

std::vector<std::string> DescribeTimelineEntry(const json& entry) {
  std::vector<std::string> out;
  if (!entry.is_object()) {
    if (!entry.is_null()) out.push_back("entry: " + entry.dump());
    return out;
  }
  // A fixed order: a failure first, then what was heard, done and said, then the new phase.
  if (entry.contains("failure")) {
    const json& f = entry["failure"];
    out.push_back("FAILURE " + StrOf(f, "reason", f.is_string() ? f.get<std::string>() : "?") +
                  (f.is_object() && f.contains("detail") ? ": " + StrOf(f, "detail") : ""));
  }
  if (entry.contains("heard") && entry["heard"].is_array()) {
    for (const json& s : entry["heard"]) out.push_back(Speech(s, true));
  }
  if (entry.contains("instruction")) {
    const json& i = entry["instruction"];
    out.push_back("instruction: " + StrOf(i, "object") + " by its " + StrOf(i, "part") +
                  (i.is_object() && i.contains("grasp_B") ? " (grasp given)" : ""));
  }
  if (entry.contains("grasp")) {
    const json& g = entry["grasp"];
    std::string s = "grasp of " + StrOf(g, "object") + " (target " + StrOf(g, "target_part") + "): ";
    s += Flag(g, "held") ? "held" : "NOT held";
    s += Flag(g, "in_authorised_area") ? ", in authorised area" : ", NOT in authorised area";
    if (Flag(g, "prohibited_contact")) s += ", PROHIBITED contact";
    s += "; touched " + Parts(g, "parts_touched");
    if (g.is_object() && g.contains("agent_sensed_success")) s += Flag(g, "agent_sensed_success") ? "; agent: success" : "; agent: failure";
    out.push_back(s);
  }
  if (entry.contains("said") && entry["said"].is_array()) {
    for (const json& s : entry["said"]) out.push_back(Speech(s, false));
  }
  if (entry.contains("phase")) out.push_back("phase -> " + StrOf(entry, "phase"));
  static const std::set<std::string> kKnown = {"failure", "phase", "heard", "said", "instruction", "grasp"};
  for (auto it = entry.begin(); it != entry.end(); ++it) {
    if (kKnown.count(it.key())) continue;
    std::string v = it.value().dump();
    if (v.size() > 160) v = v.substr(0, 157) + "...";
    out.push_back(it.key() + ": " + v);
  }
  return out;
}

std::string DescribeTimelineEntryLine(const std::string& entry_json_text) {
  if (entry_json_text.empty() || entry_json_text == "{}") return "";
  std::string s;
  for (const std::string& d : DescribeTimelineEntry(ParseTimelineEntry(entry_json_text))) s += (s.empty() ? "" : "; ") + d;
  return s;
}

}  // namespace irl::reports
