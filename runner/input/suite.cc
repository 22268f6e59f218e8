#include "runner/input/suite.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>
#include <system_error>
#include <utility>

#include "runner/input/input_error.h"
#include "sim/hash.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;

// The identity of a file for cycle detection.
std::string Identity(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
  return ec ? fs::absolute(path).lexically_normal().string() : p.string();
}

fs::path Directory(const std::string& file) {
  const fs::path p(file);
  return p.has_parent_path() ? p.parent_path() : fs::path(".");
}

// path relative to the folder `base` (both as given; lexical, no file system access).
std::string RelativeTo(const fs::path& path, const fs::path& base) {
  const fs::path a = fs::absolute(path).lexically_normal();
  const fs::path b = fs::absolute(base).lexically_normal();
  const fs::path rel = a.lexically_relative(b);
  return rel.empty() ? a.string() : rel.string();
}

struct EntryOrigin {
  std::string file;
  std::string key_path;
};

class SuiteReader {
 public:
  SuiteReader(std::string assets_dir, Suite* out) : assets_(std::move(assets_dir)), out_(out) {}

  // chain: the suite files being read, outermost first (for cycle messages).
  void Read(const std::string& path, std::vector<std::string>* chain_ids,
            std::vector<std::string>* chain_names) {
    const std::string text = ReadTextFile(path);
    out_->files.push_back(path);
    hash_ = sim::Fnv1a64(text.data(), text.size(), hash_);
    const char sep = '\0';
    hash_ = sim::Fnv1a64(&sep, 1, hash_);

    const Json root = ParseJsonText(text, path);
    const JsonReader r(root, path, "");
    const bool top = chain_ids->size() == 1;
    r.ExpectVersionedRoot("a suite", kSuiteSchemaVersion);
    r.ExpectObject({"schema_version", "name", "description", "entries", "include"});
    const std::string name = r.At("name").Identifier();
    std::string description;
    if (const auto d = r.Find("description")) description = d->String();
    if (top) {
      out_->name = name;
      out_->description = description;
    }
    if (!r.Has("entries") && !r.Has("include")) {
      r.Fail("a suite needs `entries` (an array of {name, scenario, expect}) or `include`");
    }
    if (const auto entries = r.Find("entries")) {
      for (const JsonReader& e : entries->Elements(0, kMaxSuiteEntries)) ReadEntry(e);
    }
    if (const auto includes = r.Find("include")) {
      for (const JsonReader& inc : includes->Elements(0, kMaxIncludeDepth * 8)) {
        const std::string written = inc.NonEmptyString();
        const std::string file = (Directory(path) / written).lexically_normal().string();
        const std::string id = Identity(file);
        const auto it = std::find(chain_ids->begin(), chain_ids->end(), id);
        if (it != chain_ids->end()) {
          std::string cycle;
          for (auto n = chain_names->begin() + (it - chain_ids->begin()); n != chain_names->end(); ++n) {
            cycle += *n + " -> ";
          }
          inc.Fail(std::string(it + 1 == chain_ids->end() ? "a suite includes itself"
                                                          : "include cycle") +
                   ": " + cycle + file);
        }
        if (chain_ids->size() >= kMaxIncludeDepth) {
          inc.Fail("includes nest deeper than " + std::to_string(kMaxIncludeDepth) + " levels");
        }
        std::error_code ec;
        if (!fs::is_regular_file(file, ec)) {
          inc.Fail("included suite `" + written + "` not found (looked for " + file + ")");
        }
        chain_ids->push_back(id);
        chain_names->push_back(file);
        Read(file, chain_ids, chain_names);
        chain_ids->pop_back();
        chain_names->pop_back();
      }
    }
  }

  std::uint64_t hash() const { return hash_; }

 private:
  void ReadEntry(const JsonReader& e) {
    e.ExpectObject({"name", "scenario", "expect"});
    SuiteEntry entry;
    entry.defined_in = e.file();
    entry.key_path = e.path();
    const JsonReader name = e.At("name");
    entry.name = name.Identifier();
    const auto seen = names_.find(entry.name);
    if (seen != names_.end()) {
      name.Fail("duplicate entry name `" + entry.name + "` (also " + seen->second.key_path +
                ".name in " + seen->second.file + "); entry names must be unique in a suite");
    }
    if (out_->entries.size() >= kMaxSuiteEntries) {
      e.Fail("a suite has at most " + std::to_string(kMaxSuiteEntries) + " entries");
    }
    names_[entry.name] = {e.file(), e.path()};

    const JsonReader scenario = e.At("scenario");
    const std::string written = scenario.NonEmptyString();
    const fs::path path = (Directory(e.file()) / written).lexically_normal();
    entry.scenario_path = path.string();
    entry.scenario = e.file() == out_->file ? written : RelativeTo(path, Directory(out_->file));
    try {
      const Scenario sc = ReadScenario(entry.scenario_path, assets_);
      entry.scenario_fnv1a64 =
          sim::HashHex(sim::Fnv1a64(sc.source_text.data(), sc.source_text.size()));
      entry.bounds = sc.expect;
    } catch (const InputError& err) {
      scenario.Fail("scenario `" + written + "` is not usable: " + err.what());
    }
    if (const auto expect = e.Find("expect")) {
      entry.bounds = ReadExpect(*expect);  // validates; the child re-reads the same text
      entry.expect = expect->json();
    }
    out_->entries.push_back(std::move(entry));
  }

  std::string assets_;
  Suite* out_;
  std::map<std::string, EntryOrigin> names_;
  std::uint64_t hash_ = sim::kFnvOffset;
};

}  // namespace

Suite ReadSuite(const std::string& path, const std::string& assets_dir) {
  Suite suite;
  suite.file = path;
  SuiteReader reader(assets_dir, &suite);
  std::vector<std::string> ids{Identity(path)};
  std::vector<std::string> names{path};
  reader.Read(path, &ids, &names);
  if (suite.entries.empty()) {
    throw InputError(path, "entries", "the suite (with its includes) has no entries; expected at least 1");
  }
  suite.content_fnv1a64 = sim::HashHex(reader.hash());
  return suite;
}

ShardSpec ReadShardSlice(const JsonReader& shard) {
  shard.ExpectObject({"index", "count"});
  ShardSpec s;
  s.count = static_cast<std::size_t>(shard.At("count").Integer(1, 10000));
  s.index = static_cast<std::size_t>(shard.At("index").Integer(1, static_cast<std::int64_t>(s.count)));
  return s;
}

ShardSpec ParseShard(const std::string& text) {
  const auto fail = [&text]() {
    throw InputError("--shard", "",
                     "found `" + EscapeInvalidUtf8(text) + "`; expected K/N with 1 <= K <= N <= 10000, e.g. 1/2");
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 >= text.size()) fail();
  const std::string k = text.substr(0, slash), n = text.substr(slash + 1);
  const auto digits = [](const std::string& s) {
    return s.size() <= 5 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (!digits(k) || !digits(n)) fail();
  ShardSpec s;
  s.index = std::stoul(k);
  s.count = std::stoul(n);
  if (s.count < 1 || s.count > 10000 || s.index < 1 || s.index > s.count) fail();
  return s;
}

}  // namespace irl::runner
