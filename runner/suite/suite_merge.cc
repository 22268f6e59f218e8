// `irlbench merge SHARD_DIR... --out DIR` for suites (runner/suite/suite_runner.h): the shard
// folders' episodes, checked to be of one suite and complete, then one result.json, junit.xml
// and report.html as an unsharded run writes them.
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "runner/exit_codes.h"
#include "runner/input/input_error.h"
#include "runner/input/json_reader.h"
#include "runner/input/suite.h"
#include "runner/output_dir.h"
#include "runner/suite/suite_output.h"
#include "runner/suite/suite_result.h"
#include "runner/suite/suite_runner.h"
#include "runner/wall_clock.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;
using Clock = WallClock;
using OJson = nlohmann::ordered_json;

fs::path Absolute(const std::string& p) { return fs::absolute(p).lexically_normal(); }

}  // namespace

int MergeShards(const std::vector<std::string>& shard_dirs, const std::string& out_dir, bool quiet) {
  const auto wall_start = Clock::now();
  struct Shard {
    std::string dir;
    std::size_t index = 0, count = 0;
    std::string hash;
    std::vector<std::string> entries;
  };
  std::vector<Shard> shards;
  std::vector<Json> docs;  // keep the parsed files alive for the readers
  docs.reserve(shard_dirs.size());
  SuiteListing listing;
  std::string suite_file;
  for (const std::string& dir : shard_dirs) {
    const std::string path = (fs::path(dir) / "shard.json").string();
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      throw InputError(path, "", "no such file; expected the output folder of `irlbench suite --shard K/N`"
                       + std::string(fs::exists(fs::path(dir) / "result.json") ? " (this looks like an unsharded suite output)" : ""));
    }
    docs.push_back(ParseJsonText(ReadTextFile(path), path));
    const JsonReader r(docs.back(), path, "");
    r.ExpectObject({"schema_version", "kind", "shard", "suite", "entries_in_shard"});
    if (r.At("schema_version").Integer(1, 1) != 1 || r.At("kind").String() != "shard") {
      r.At("kind").Fail("expected \"shard\"");
    }
    Shard s;
    s.dir = dir;
    const JsonReader sh = r.At("shard");
    const ShardSpec slice = ReadShardSlice(sh);
    s.index = slice.index;
    s.count = slice.count;
    const JsonReader su = r.At("suite");
    su.ExpectObject({"file", "fnv1a64", "name", "description", "entries"});
    s.hash = su.At("fnv1a64").String();
    for (const JsonReader& e : r.At("entries_in_shard").Elements(0, kMaxSuiteEntries)) {
      s.entries.push_back(e.Identifier());
    }
    if (shards.empty()) {
      suite_file = su.At("file").String();
      listing.name = su.At("name").Identifier();
      listing.description = su.At("description").String();
      for (const JsonReader& e : su.At("entries").Elements(1, kMaxSuiteEntries)) {
        e.ExpectObject({"name", "scenario"});
        listing.entries.push_back({e.At("name").Identifier(), e.At("scenario").String()});
      }
    } else {
      const Shard& first = shards.front();
      if (s.hash != first.hash) {
        su.At("fnv1a64").Fail("shard of another suite (or of a changed suite file): hash " + s.hash +
                              ", but " + first.dir + " has " + first.hash + " (suite " + suite_file + ")");
      }
      if (s.count != first.count) {
        sh.At("count").Fail("shard " + std::to_string(s.index) + "/" + std::to_string(s.count) +
                            ", but " + first.dir + " is a shard of " + std::to_string(first.count));
      }
    }
    for (const Shard& o : shards) {
      if (o.index == s.index) {
        sh.At("index").Fail("shard " + std::to_string(s.index) + "/" + std::to_string(s.count) +
                            " is given twice: " + o.dir + " and " + dir);
      }
    }
    shards.push_back(std::move(s));
  }
  if (shards.empty()) throw InputError("merge", "", "no shard folders given");
  const std::size_t n = shards.front().count;
  std::vector<std::string> missing_shards;
  std::map<std::size_t, const Shard*> by_index;
  for (const Shard& s : shards) by_index[s.index] = &s;
  for (std::size_t k = 1; k <= n; ++k) {
    if (!by_index.count(k)) missing_shards.push_back(std::to_string(k) + "/" + std::to_string(n));
  }
  // Every entry present exactly once, in the shard its index says.
  std::vector<std::string> missing_entries;
  std::map<std::string, std::string> source;  // entry -> episode folder
  for (std::size_t i = 0; i < listing.entries.size(); ++i) {
    const std::string& name = listing.entries[i].name;
    std::vector<const Shard*> holders;
    for (const Shard& s : shards) {
      if (std::find(s.entries.begin(), s.entries.end(), name) != s.entries.end()) holders.push_back(&s);
    }
    if (holders.size() > 1) {
      throw InputError(holders[1]->dir + "/shard.json", "entries_in_shard",
                       "entry `" + name + "` is present twice: in " + holders[0]->dir + " and " + holders[1]->dir);
    }
    if (holders.empty()) {
      missing_entries.push_back(name + " (shard " + std::to_string(i % n + 1) + "/" + std::to_string(n) + ")");
      continue;
    }
    const fs::path ep = fs::path(holders[0]->dir) / "episodes" / name;
    if (!fs::exists(ep / "result.json") && !fs::exists(ep / "error.json")) {
      missing_entries.push_back(name + " (no complete episode in " + ep.string() + ")");
      continue;
    }
    source[name] = ep.string();
  }
  if (!missing_shards.empty() || !missing_entries.empty()) {
    std::string msg;
    if (!missing_shards.empty()) {
      msg += "missing shard(s) ";
      for (std::size_t i = 0; i < missing_shards.size(); ++i) msg += (i ? ", " : "") + missing_shards[i];
      msg += "; ";
    }
    msg += "entries missing: ";
    for (std::size_t i = 0; i < missing_entries.size(); ++i) msg += (i ? ", " : "") + missing_entries[i];
    throw InputError("merge", "", msg + " (suite " + suite_file + ")");
  }

  // Write: each episode folder atomically, then the suite files, result.json last.
  const fs::path out = Absolute(out_dir);
  const fs::path episodes = out / "episodes";
  std::error_code ec;
  fs::create_directories(episodes, ec);
  if (ec) throw std::runtime_error(episodes.string() + ": cannot create: " + ec.message());
  for (const char* f : {"result.json", "junit.xml", "timing.json", "shard.json", "report.html"}) fs::remove(out / f, ec);
  OJson timing = {{"wall_s", 0.0}, {"shards", OJson::array()}, {"episodes", OJson::array()}};
  for (const SuiteListing::Entry& e : listing.entries) {
    const fs::path from = source[e.name];
    if (Absolute(from.string()) == episodes / e.name) continue;  // merging in place
    OutputDir d((episodes / e.name).string());
    for (const fs::directory_entry& f : fs::directory_iterator(from)) {
      if (f.is_regular_file()) d.Write(f.path().filename().string(), Slurp(f.path()));
    }
    d.Commit();
  }
  for (std::size_t k = 1; k <= n; ++k) {
    const nlohmann::json t = nlohmann::json::parse(Slurp(fs::path(by_index[k]->dir) / "timing.json"), nullptr, false);
    const double w = !t.is_discarded() && t.is_object() ? t.value("wall_s", 0.0) : 0.0;
    timing["shards"].push_back({{"dir", by_index[k]->dir}, {"wall_s", w}});
    if (!t.is_discarded() && t.is_object() && t.contains("episodes")) {
      for (const auto& ep : t["episodes"]) timing["episodes"].push_back(OJson::parse(ep.dump()));
    }
  }
  const SuiteResult r = BuildSuiteResult(listing, episodes.string());
  const double wall = Seconds(Clock::now() - wall_start);
  timing["wall_s"] = wall;
  WriteFileAtomic((out / "junit.xml").string(), r.junit_xml);
  WriteFileAtomic((out / "timing.json").string(), timing.dump(2) + "\n");
  WriteSuiteReport(out, r.result_json);
  WriteFileAtomic((out / "result.json").string(), r.result_json);
  if (!quiet) {
    std::cerr << "merged " << shards.size() << " shard(s), " << listing.entries.size()
              << " episode(s) -> " << out.string() << "\n";
  }
  PrintSummary(r, out, wall, "merged suite");
  return r.all_passed() ? kExitOk : kExitFailed;
}

}  // namespace irl::runner
