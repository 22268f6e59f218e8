#include "runner/suite/suite_result.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "reports/junit.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;
using OJson = nlohmann::ordered_json;

// The parsed JSON object in path, or null if missing or not a JSON object.
OJson ReadJsonObject(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return nullptr;
  std::ostringstream s;
  s << f.rdbuf();
  OJson j = OJson::parse(s.str(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return nullptr;
  return j;
}

reports::JunitCase NewCase(const std::string& classname, const std::string& name) {
  reports::JunitCase c;
  c.classname = classname;
  c.name = name;
  return c;
}

std::string StringOr(const OJson& j, const char* key, const std::string& fallback) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : fallback;
}

}  // namespace

std::string EpisodeErrorJson(const std::string& name, const EpisodeError& e) {
  OJson err = {{"type", e.type}, {"reason", e.reason}};
  err["signal"] = e.signal.empty() ? OJson(nullptr) : OJson(e.signal);
  err["exit_code"] = e.exit_code >= 0 ? OJson(e.exit_code) : OJson(nullptr);
  err["tick"] = e.tick >= 0 ? OJson(e.tick) : OJson(nullptr);
  if (e.last_timeline_tick >= 0 && !e.last_timeline.empty()) {
    OJson entry = OJson::parse(e.last_timeline, nullptr, false);
    if (entry.is_discarded()) entry = e.last_timeline;
    err["last_timeline"] = {{"tick", e.last_timeline_tick}, {"entry", entry}};
  } else {
    err["last_timeline"] = nullptr;
  }
  err["stderr_tail"] = e.stderr_tail;
  const OJson j = {{"schema_version", 1}, {"kind", "episode_error"}, {"name", name}, {"error", err}};
  return j.dump(2) + "\n";
}

SuiteResult BuildSuiteResult(const SuiteListing& listing, const std::string& episodes_dir) {
  using reports::JunitCase;
  SuiteResult r;
  reports::JunitSuite junit;
  junit.name = listing.name;
  OJson entries = OJson::array();
  for (const SuiteListing::Entry& e : listing.entries) {
    ++r.episodes;
    const std::string classname = listing.name + "." + e.name;
    const fs::path dir = fs::path(episodes_dir) / e.name;
    OJson entry = {{"name", e.name}, {"scenario", e.scenario}};
    const OJson result = ReadJsonObject(dir / "result.json");
    if (result.is_object() && StringOr(result, "kind", "") == "episode") {
      const std::string outcome = StringOr(result, "outcome", "failed") == "passed" ? "passed" : "failed";
      entry["outcome"] = outcome;
      if (result.contains("failure")) entry["failure"] = result["failure"];
      entry["metrics"] = result.value("metrics", OJson(nullptr));
      const OJson thresholds = result.value("thresholds", OJson::array());
      entry["thresholds"] = thresholds;
      int failed_here = 0;
      for (const OJson& t : thresholds) {
        ++r.thresholds_total;
        JunitCase c;
        c.classname = classname;
        c.name = StringOr(t, "metric", "?");
        const bool ok = t.value("passed", false);
        if (!ok) {
          ++r.thresholds_failed;
          ++failed_here;
          c.status = JunitCase::Status::kFailure;
          c.type = "threshold";
          c.message = StringOr(t, "message", c.name + " failed");
          r.problems.push_back("FAIL  " + e.name + ": " + c.message);
        }
        junit.cases.push_back(std::move(c));
      }
      if (outcome == "passed") {
        ++r.passed;
        if (thresholds.empty()) junit.cases.push_back(NewCase(classname, "episode"));
      } else {
        ++r.failed;
        // The episode's own failure (e.g. physics divergence), or failed without a reason.
        if (result.contains("failure") || failed_here == 0) {
          JunitCase c = NewCase(classname, "episode");
          c.status = JunitCase::Status::kFailure;
          c.type = "episode";
          const OJson failure = result.value("failure", OJson::object());
          c.message = "episode failed: " + StringOr(failure, "reason", "outcome failed");
          if (failure.contains("tick")) c.message += " at tick " + failure["tick"].dump();
          c.detail = StringOr(failure, "detail", "");
          r.problems.push_back("FAIL  " + e.name + ": " + c.message);
          junit.cases.push_back(std::move(c));
        }
      }
    } else {
      ++r.errored;
      OJson error;
      const OJson record = ReadJsonObject(dir / "error.json");
      if (record.is_object() && record.contains("error") && record["error"].is_object()) {
        error = record["error"];
      } else {
        error = {{"type", "no_result"},
                 {"reason", "no complete episode output (result.json or error.json) in episodes/" + e.name}};
      }
      entry["outcome"] = "error";
      entry["error"] = StringOr(error, "reason", "episode error");
      entry["error_detail"] = error;
      entry["metrics"] = nullptr;
      entry["thresholds"] = OJson::array();
      JunitCase c = NewCase(classname, "episode");
      c.status = JunitCase::Status::kError;
      c.type = StringOr(error, "type", "error");
      c.message = StringOr(error, "reason", "episode error");
      c.detail = StringOr(error, "stderr_tail", "");
      r.problems.push_back("ERROR " + e.name + ": " + c.message);
      junit.cases.push_back(std::move(c));
    }
    entries.push_back(std::move(entry));
  }
  OJson result = {
      {"schema_version", kSuiteResultSchemaVersion},
      {"kind", "suite"},
      {"name", listing.name},
      {"description", listing.description},
      {"outcome", r.all_passed() ? "passed" : "failed"},
      {"totals", {{"episodes", r.episodes}, {"passed", r.passed}, {"failed", r.failed},
                  {"errored", r.errored}, {"thresholds", r.thresholds_total},
                  {"thresholds_failed", r.thresholds_failed}}},
      {"entries", entries},
  };
  r.result_json = result.dump(2) + "\n";
  r.junit_xml = reports::WriteJunitXml(junit);
  return r;
}

std::string SuiteSummaryText(const SuiteResult& r) {
  std::string s;
  for (const std::string& p : r.problems) s += "  " + p + "\n";
  s += std::to_string(r.episodes) + " episode(s): " + std::to_string(r.passed) + " passed, " +
       std::to_string(r.failed) + " failed, " + std::to_string(r.errored) + " errored; " +
       std::to_string(r.thresholds_total - r.thresholds_failed) + " of " +
       std::to_string(r.thresholds_total) + " threshold(s) met\n";
  return s;
}

}  // namespace irl::runner
