// Identity mode of `irlbench compare --expect-identical`: every result.json and recording (*.rec)
// under both folders byte-identical, else the first difference by file, key path or byte offset.
#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "runner/compare/compare.h"
#include "runner/input/json_reader.h"

namespace irl::runner::compare {
namespace {

namespace fs = std::filesystem;

bool Compared(const fs::path& p) { return p.filename() == "result.json" || p.extension() == ".rec"; }

// Top-level files first (a suite's result.json before its episodes'), then by path.
struct ShallowFirst {
  bool operator()(const std::string& a, const std::string& b) const {
    const auto depth = [](const std::string& s) { return std::count(s.begin(), s.end(), '/'); };
    return depth(a) != depth(b) ? depth(a) < depth(b) : a < b;
  }
};
using FileSet = std::set<std::string, ShallowFirst>;

// Relative paths (generic form) of the compared files under dir.
FileSet ComparedFiles(const std::string& dir) {
  FileSet files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file() && Compared(it->path())) {
      files.insert(fs::relative(it->path(), dir).generic_string());
    }
  }
  return files;
}

std::string Short(const Json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

std::string Child(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

// The first differing key path of a and b below path; *what says how they differ.
bool FirstDifference(const Json& a, const Json& b, const std::string& path, std::string* where, std::string* what) {
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      const auto other = b.find(it.key());
      if (other == b.end()) {
        *where = Child(path, it.key());
        *what = "only in BASE";
        return true;
      }
      if (FirstDifference(it.value(), *other, Child(path, it.key()), where, what)) return true;
    }
    for (auto it = b.begin(); it != b.end(); ++it) {
      if (!a.contains(it.key())) {
        *where = Child(path, it.key());
        *what = "only in NEW";
        return true;
      }
    }
    return false;
  }
  if (a.is_array() && b.is_array()) {
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (FirstDifference(a[i], b[i], path + "[" + std::to_string(i) + "]", where, what)) return true;
    }
    if (a.size() != b.size()) {
      *where = path + "[" + std::to_string(n) + "]";
      *what = a.size() > b.size() ? "only in BASE (" + std::to_string(a.size()) + " vs " + std::to_string(b.size()) +
                                        " elements)"
                                  : "only in NEW (" + std::to_string(a.size()) + " vs " + std::to_string(b.size()) +
                                        " elements)";
      return true;
    }
    return false;
  }
  if (a != b || a.type() != b.type()) {
    *where = path;
    *what = "BASE " + Short(a) + ", NEW " + Short(b);
    return true;
  }
  return false;
}

long long FirstDifferingByte(const std::string& a, const std::string& b) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i] != b[i]) return static_cast<long long>(i);
  }
  return a.size() == b.size() ? -1 : static_cast<long long>(n);
}

}  // namespace

std::string FirstDifferingKeyPath(const Json& a, const Json& b) {
  std::string where, what;
  return FirstDifference(a, b, "", &where, &what) ? (where.empty() ? "(root)" : where) : "";
}

IdentityReport CheckIdentical(const std::string& base_dir, const std::string& new_dir) {
  IdentityReport r;
  const FileSet base = ComparedFiles(base_dir), next = ComparedFiles(new_dir);
  FileSet all = base;
  all.insert(next.begin(), next.end());
  for (const std::string& rel : all) {
    ++r.files_compared;
    if (!r.identical) continue;  // counted; the first difference is already named
    if (!base.count(rel) || !next.count(rel)) {
      r.identical = false;
      r.first_file = rel;
      r.message = rel + ": only in " + (base.count(rel) ? "BASE" : "NEW");
      continue;
    }
    const std::string a = ReadTextFile((fs::path(base_dir) / rel).string());
    const std::string b = ReadTextFile((fs::path(new_dir) / rel).string());
    if (a == b) continue;
    r.identical = false;
    r.first_file = rel;
    r.first_byte_offset = FirstDifferingByte(a, b);
    if (fs::path(rel).extension() == ".json") {
      const Json ja = Json::parse(a, nullptr, false), jb = Json::parse(b, nullptr, false);
      std::string where, what;
      if (!ja.is_discarded() && !jb.is_discarded() && FirstDifference(ja, jb, "", &where, &what)) {
        r.first_key_path = where.empty() ? "(root)" : where;
        r.message = rel + ": first difference at " + r.first_key_path + " (" + what + ")";
        continue;
      }
    }
    r.message = rel + ": first difference at byte " + std::to_string(r.first_byte_offset) + " (sizes " +
                std::to_string(a.size()) + " and " + std::to_string(b.size()) + " bytes)";
  }
  if (r.identical) r.message = std::to_string(r.files_compared) + " file(s) byte-identical";
  return r;
}

}  // namespace irl::runner::compare
