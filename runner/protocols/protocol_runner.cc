#include "runner/protocols/protocol_runner.h"

#include "runner/exit_codes.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "runner/input/input_error.h"
#include "runner/input/json_reader.h"
#include "runner/output_dir.h"
#include "runner/protocols/protocol_files.h"
#include "runner/suite/child_pool.h"
#include "runner/wall_clock.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = irl::runner::WallClock;
using irl::runner::Seconds;

constexpr std::size_t kStderrTailLines = 20;
constexpr const char* kFaultEnv = "IRLBENCH_TEST_CELL_FAULT";


fs::path Absolute(const std::string& p) { return fs::absolute(p).lexically_normal(); }

std::string OneDecimal(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.1f", v);
  return b;
}

std::string StderrTail(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  std::string tail;
  for (std::size_t i = lines.size() > kStderrTailLines ? lines.size() - kStderrTailLines : 0; i < lines.size(); ++i) {
    tail += lines[i] + "\n";
  }
  return tail;
}

// The error record of a cell whose child did not leave a complete part, or null if it did.
json ChildError(const ChildExit& how, bool complete, double timeout_s, const std::string& stderr_text) {
  const std::string tail = StderrTail(stderr_text);
  json e;
  if (how.timed_out) {
    char b[64];
    std::snprintf(b, sizeof b, "timeout after %g s", timeout_s);
    e = {{"type", "timeout"}, {"reason", b}};
  } else if (WIFSIGNALED(how.status)) {
    const int sig = WTERMSIG(how.status);
    e = {{"type", "crash"},
         {"signal", SignalName(sig)},
         {"reason", "killed by signal " + SignalName(sig) + " (" + strsignal(sig) + ")"}};
  } else if (WIFEXITED(how.status) && WEXITSTATUS(how.status) == 0) {
    if (complete) return nullptr;
    e = {{"type", "no_result"}, {"reason", "exited with status 0 but wrote no complete part.json"}};
  } else {
    const int code = WIFEXITED(how.status) ? WEXITSTATUS(how.status) : -1;
    std::string last = tail;
    while (!last.empty() && last.back() == '\n') last.pop_back();
    if (last.rfind('\n') != std::string::npos) last = last.substr(last.rfind('\n') + 1);
    e = {{"type", "exit_status"}, {"exit_code", code},
         {"reason", "exited with status " + std::to_string(code) + (last.empty() ? "" : ": " + last)}};
  }
  e["stderr_tail"] = tail;
  return e;
}

// Wall seconds per cell index of the run that wrote timing_json, for cells whose labels still
// match; empty without one.
std::map<std::string, double> PreviousDurations(const fs::path& timing_json, const std::vector<ProtocolCellSpec>& specs) {
  std::map<std::string, double> out;
  const json t = ParseFileOrNull(timing_json);
  if (!t.is_object() || !t.contains("cells") || !t["cells"].is_array()) return out;
  for (std::size_t i = 0; i < t["cells"].size(); ++i) {
    const json& c = t["cells"][i];
    if (!c.is_object()) continue;
    const std::size_t k = c.contains("cell") && c["cell"].is_number_unsigned() ? c["cell"].get<std::size_t>() : i;
    if (k >= specs.size() || c.value("labels", json()) != specs[k].labels) continue;
    double s = 0.0;
    for (const char* key : {"process_wall_s", "wall_s"}) {
      if (s <= 0.0 && c.contains(key) && c[key].is_number()) s = c[key].get<double>();
    }
    if (s > 0.0) out[std::to_string(k)] = s;
  }
  return out;
}

void RemovePartials(const fs::path& cells, const std::string& name, pid_t pid) {
  std::error_code ec;
  const std::string base = "." + name + ".partial-" + std::to_string(pid);
  fs::remove_all(cells / base, ec);
  fs::remove_all(cells / (base + ".old"), ec);
}

}  // namespace

ProtocolJobsResult RunProtocolJobs(const Protocol& p, const ProtocolJobsOptions& opt) {
  const auto wall_start = Clock::now();
  const std::vector<ProtocolCellSpec> specs = ProtocolCells(p);
  const fs::path out = Absolute(opt.out_dir);
  const fs::path cells_dir = out / "cells", logs = out / "logs";
  std::error_code ec;
  fs::create_directories(cells_dir, ec);
  if (ec) throw std::runtime_error(cells_dir.string() + ": cannot create: " + ec.message());
  fs::create_directories(logs, ec);
  const std::map<std::string, double> previous = PreviousDurations(out / "timing.json", specs);
  RemoveProtocolRunFiles(out);  // no stale result may survive into this run

  std::vector<std::size_t> slice;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    if (!opt.shard || InShard(k, *opt.shard)) slice.push_back(k);
  }
  int render_threads = opt.render_threads;
  if (render_threads <= 0) {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    render_threads = std::max(1, static_cast<int>(cores) / std::max(1, opt.jobs));
  }
  std::vector<ChildJob> jobs;
  std::vector<std::string> names;
  std::vector<bool> skipped;
  std::size_t n_skipped = 0;
  for (std::size_t k : slice) {
    const std::string name = std::to_string(k);
    names.push_back(name);
    const bool skip = opt.resume && !CompleteCellPart(cells_dir / name, p, k, specs[k], opt.max_evaluations).is_null();
    skipped.push_back(skip);
    n_skipped += skip;
    jobs.push_back({{opt.self_exe, "--assets", Absolute(opt.assets_dir).string(), "protocol", Absolute(p.file).string(),
                     "--cell", name, "--out", (cells_dir / name).string(), "--render-threads",
                     std::to_string(render_threads), "--max-evaluations", std::to_string(opt.max_evaluations)},
                    (logs / ("cell_" + name + ".stdout")).string(),
                    (logs / ("cell_" + name + ".stderr")).string()});
  }
  std::vector<std::size_t> order;
  for (std::size_t i : LongestFirst(names, previous)) {
    if (!skipped[i]) order.push_back(i);
  }
  if (!opt.quiet) {
    std::cerr << "protocol " << p.name << ": " << slice.size() << " cell(s)";
    if (opt.shard) std::cerr << " (shard " << opt.shard->index << "/" << opt.shard->count << " of " << specs.size() << ")";
    if (n_skipped) std::cerr << ", " << n_skipped << " already complete (--resume)";
    std::cerr << ", " << opt.jobs << " at a time -> " << out.string() << "\n";
    if (!previous.empty()) {
      std::cerr << "longest first (durations of the previous run in " << (out / "timing.json").string() << "): cells";
      for (std::size_t i : order) std::cerr << " " << names[i];
      std::cerr << "\n";
    }
  }

  std::vector<double> process_wall(slice.size(), 0.0), started(slice.size(), 0.0);
  std::size_t done = n_skipped;
  int errored = 0;
  ChildPoolOptions pool;
  pool.jobs = opt.jobs;
  pool.timeout_s = opt.cell_timeout_s;
  pool.memory_mb = opt.cell_memory_mb;
  pool.what = "irlbench protocol";
  const auto on_start = [&](std::size_t i) {
    std::error_code e;
    fs::remove_all(cells_dir / names[i], e);  // a crash must not leave an older complete part in place
  };
  const auto on_exit = [&](std::size_t i, const ChildExit& how) {
    const std::size_t k = slice[i];
    const fs::path dir = cells_dir / names[i];
    process_wall[i] = how.wall_s;
    started[i] = how.started_s;
    RemovePartials(cells_dir, names[i], how.pid);
    const bool complete = !CompleteCellPart(dir, p, k, specs[k], opt.max_evaluations).is_null();
    const json err = ChildError(how, complete, opt.cell_timeout_s, SlurpFile(jobs[i].stderr_path));
    std::string outcome;
    if (!err.is_null()) {
      ++errored;
      OutputDir d(dir.string());
      json record = {{"cell", k}, {"labels", specs[k].labels}};
      record.update(err);
      d.Write("error.json", record.dump(2) + "\n");
      d.Commit();
      outcome = "error (" + err["reason"].get<std::string>() + ")";
    } else {
      const json part = ParseFileOrNull(dir / "part.json");
      outcome = part["part"]["row"].value("ours", std::string("?"));
    }
    ++done;
    if (!opt.quiet) {
      std::cerr << "[" << done << "/" << slice.size() << "] cell " << k << " " << specs[k].labels.dump() << ": "
                << outcome << " in " << OneDecimal(how.wall_s) << " s\n";
    }
  };
  const auto on_killed = [&](std::size_t i, pid_t pid) { RemovePartials(cells_dir, names[i], pid); };
  const int stop = RunChildren(jobs, order, pool, on_start, on_exit, nullptr, on_killed);
  ProtocolJobsResult res;
  res.errored_cells = errored;
  if (stop) {
    std::cerr << "\ninterrupted by " << SignalName(stop) << ": " << done << " of " << slice.size()
              << " cell(s) complete in " << cells_dir.string() << "; no result.json was written.\n"
              << "resume with: irlbench protocol " << opt.protocol_arg << " --out " << opt.out_dir << " --jobs "
              << opt.jobs << " --resume";
    if (opt.shard) std::cerr << " --shard " << opt.shard->index << "/" << opt.shard->count;
    if (opt.max_evaluations) std::cerr << " --max-evaluations " << opt.max_evaluations;
    std::cerr << "\n";
    res.exit_code = 128 + stop;
    return res;
  }

  json schedule = json::array();
  for (std::size_t i : order) schedule.push_back(slice[i]);
  const auto cell_timing = [&](json t, std::size_t i) {
    t["cell"] = slice[i];
    t["skipped"] = static_cast<bool>(skipped[i]);
    t["process_wall_s"] = process_wall[i];
    t["started_s"] = started[i];
    return t;
  };
  if (opt.shard) {
    json timing = {{"wall_s", Seconds(Clock::now() - wall_start)}, {"jobs", opt.jobs}, {"cells", json::array()},
                   {"schedule", schedule}};
    for (std::size_t i = 0; i < slice.size(); ++i) {
      json t = ParseFileOrNull(cells_dir / names[i] / "timing.json");
      if (!t.is_object()) t = json::object();
      t.erase("trust");
      t["labels"] = specs[slice[i]].labels;
      timing["cells"].push_back(cell_timing(t, i));
    }
    const json shard = {
        {"schema_version", 1},
        {"kind", "protocol_shard"},
        {"shard", {{"index", opt.shard->index}, {"count", opt.shard->count}}},
        {"protocol",
         {{"file", Absolute(p.file).string()}, {"fnv1a64", ProtocolHash(p)}, {"name", p.name},
          {"cells", specs.size()}, {"max_evaluations", opt.max_evaluations}, {"source_text", p.source_text}}},
        {"cells_in_shard", slice},
    };
    WriteFileAtomic((out / "timing.json").string(), timing.dump(2) + "\n");
    WriteFileAtomic((out / "shard.json").string(), shard.dump(2) + "\n");
    std::cout << "protocol shard " << opt.shard->index << "/" << opt.shard->count << ": " << slice.size() - errored
              << " of " << slice.size() << " cell(s) complete in " << cells_dir.string()
              << (errored ? " (" + std::to_string(errored) + " errored)" : std::string()) << "\n"
              << "merge the shards with: irlbench merge DIR1 DIR2 ... --out DIR\n";
    res.exit_code = errored ? kExitFailed : kExitOk;
    return res;
  }

  std::vector<ProtocolCellOutput> outputs;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    outputs.push_back(ReadCellOutput(cells_dir / std::to_string(k), p, k, specs[k], opt.max_evaluations));
  }
  ProtocolRunOptions ro;
  ro.assets_dir = opt.assets_dir;
  ro.max_evaluations = opt.max_evaluations;
  ProtocolOutput po = AssembleProtocol(p, ro, outputs, Seconds(Clock::now() - wall_start));
  po.timing["jobs"] = opt.jobs;
  po.timing["schedule"] = schedule;
  for (std::size_t i = 0; i < slice.size(); ++i) po.timing["cells"][slice[i]] = cell_timing(po.timing["cells"][slice[i]], i);
  WriteAssembledProtocol(out, po);
  res.exit_code = po.thresholds_met ? kExitOk : kExitFailed;
  res.output = std::move(po);
  return res;
}

void RunProtocolCellChild(const Protocol& p, const ProtocolRunOptions& opt, std::size_t k, const std::string& cell_dir) {
  const std::vector<ProtocolCellSpec> specs = ProtocolCells(p);
  if (k >= specs.size()) {
    throw InputError("--cell", "", "cell " + std::to_string(k) + " is out of range: " + p.file + " has " +
                                       std::to_string(specs.size()) + " cell(s), 0.." +
                                       std::to_string(specs.size() - 1));
  }
  const char* fault = std::getenv(kFaultEnv);
  if (fault && std::string(fault).rfind(std::to_string(k) + ":", 0) == 0) {
    const std::string kind = std::string(fault).substr(std::to_string(k).size() + 1);
    std::cerr << "test fault injection (" << kFaultEnv << "): cell " << k << " " << kind << std::endl;
    if (kind == "abort") std::abort();
    if (kind == "segfault") raise(SIGSEGV);
    if (kind == "spin") {
      for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    }
  }
  const ProtocolCellOutput o = RunProtocolCell(p, opt, k);
  const json part = {{"schema_version", 1},
                     {"kind", "protocol_cell"},
                     {"protocol_fnv1a64", ProtocolHash(p)},
                     {"cell", k},
                     {"labels", specs[k].labels},
                     {"max_evaluations", opt.max_evaluations},
                     {"part", o.part}};
  OutputDir d(cell_dir);
  d.Write("part.json", part.dump(2) + "\n");
  d.Write("timing.json", o.timing.dump(2) + "\n");
  d.Write(kCellPicturesFile, o.pictures.dump() + "\n");
  d.Commit();
}

bool IsProtocolShard(const std::string& dir) {
  const json j = ParseFileOrNull(fs::path(dir) / "shard.json");
  return j.is_object() && j.value("kind", "") == "protocol_shard";
}

ProtocolJobsResult MergeProtocolShards(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                                       const std::string& assets_dir, bool quiet) {
  const auto wall_start = Clock::now();
  if (shard_dirs.empty()) throw InputError("merge", "", "no shard folders given");
  struct Shard {
    std::string dir;
    std::size_t index = 0, count = 0;
    std::vector<std::size_t> cells;
  };
  std::vector<Shard> shards;
  std::vector<Json> docs;
  docs.reserve(shard_dirs.size());
  std::string hash, source, file;
  std::size_t n_cells = 0;
  std::int64_t max_eval = 0;
  for (const std::string& dir : shard_dirs) {
    const std::string path = (fs::path(dir) / "shard.json").string();
    if (!fs::exists(path)) {
      throw InputError(path, "", "no such file; expected the output folder of `irlbench protocol --shard K/N`");
    }
    docs.push_back(ParseJsonText(ReadTextFile(path), path));
    const JsonReader r(docs.back(), path, "");
    r.ExpectObject({"schema_version", "kind", "shard", "protocol", "cells_in_shard"});
    if (r.At("schema_version").Integer(1, 1) != 1 || r.At("kind").String() != "protocol_shard") {
      r.At("kind").Fail("expected \"protocol_shard\" (every folder must be a shard of one protocol)");
    }
    Shard s;
    s.dir = dir;
    const JsonReader sh = r.At("shard");
    const ShardSpec slice = ReadShardSlice(sh);
    s.index = slice.index;
    s.count = slice.count;
    const JsonReader pr = r.At("protocol");
    pr.ExpectObject({"file", "fnv1a64", "name", "cells", "max_evaluations", "source_text"});
    const std::string h = pr.At("fnv1a64").String();
    const std::int64_t me = pr.At("max_evaluations").Integer(0, 100000);
    for (const JsonReader& c : r.At("cells_in_shard").Elements(0, 100000)) {
      s.cells.push_back(static_cast<std::size_t>(c.Integer(0, 100000)));
    }
    if (shards.empty()) {
      hash = h;
      source = pr.At("source_text").String();
      file = pr.At("file").String();
      n_cells = static_cast<std::size_t>(pr.At("cells").Integer(1, 100000));
      max_eval = me;
    } else {
      const Shard& first = shards.front();
      if (h != hash) {
        pr.At("fnv1a64").Fail("shard of another protocol (or of a changed protocol file): hash " + h + ", but " +
                              first.dir + " has " + hash + " (protocol " + file + ")");
      }
      if (me != max_eval) {
        pr.At("max_evaluations").Fail("run with --max-evaluations " + std::to_string(me) + ", but " + first.dir +
                                      " with " + std::to_string(max_eval));
      }
      if (s.count != first.count) {
        sh.At("count").Fail("shard " + std::to_string(s.index) + "/" + std::to_string(s.count) + ", but " +
                            first.dir + " is a shard of " + std::to_string(first.count));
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
  const Protocol p = ParseProtocol(source, file, assets_dir);
  const std::vector<ProtocolCellSpec> specs = ProtocolCells(p);
  if (specs.size() != n_cells) {
    throw InputError(shard_dirs[0] + "/shard.json", "protocol.cells",
                     std::to_string(n_cells) + " cell(s), but its protocol has " + std::to_string(specs.size()));
  }
  // Every cell present once, complete or with its error record.
  std::vector<std::string> missing;
  std::vector<fs::path> from(specs.size());
  const std::size_t n = shards.front().count;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const Shard* holder = nullptr;
    for (const Shard& s : shards) {
      if (std::find(s.cells.begin(), s.cells.end(), k) != s.cells.end()) holder = &s;
    }
    const std::string where = "cell " + std::to_string(k) + " (shard " + std::to_string(k % n + 1) + "/" +
                              std::to_string(n) + ")";
    if (!holder) {
      missing.push_back(where);
      continue;
    }
    from[k] = fs::path(holder->dir) / "cells" / std::to_string(k);
    if (CompleteCellPart(from[k], p, k, specs[k], static_cast<int>(max_eval)).is_null() &&
        !fs::exists(from[k] / "error.json")) {
      missing.push_back(where + ": no complete cell in " + from[k].string());
    }
  }
  if (!missing.empty()) {
    std::string msg = "cells missing: ";
    for (std::size_t i = 0; i < missing.size(); ++i) msg += (i ? ", " : "") + missing[i];
    throw InputError("merge", "", msg + " (protocol " + file + ")");
  }

  const fs::path out = Absolute(out_dir);
  const fs::path cells_dir = out / "cells";
  std::error_code ec;
  fs::create_directories(cells_dir, ec);
  if (ec) throw std::runtime_error(cells_dir.string() + ": cannot create: " + ec.message());
  RemoveProtocolRunFiles(out);
  for (std::size_t k = 0; k < specs.size(); ++k) {
    if (Absolute(from[k].string()) == cells_dir / std::to_string(k)) continue;  // merging in place
    OutputDir d((cells_dir / std::to_string(k)).string());
    for (const fs::directory_entry& f : fs::directory_iterator(from[k])) {
      if (f.is_regular_file()) d.Write(f.path().filename().string(), SlurpFile(f.path()));
    }
    d.Commit();
  }
  std::vector<ProtocolCellOutput> outputs;
  int errored = 0;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    outputs.push_back(ReadCellOutput(cells_dir / std::to_string(k), p, k, specs[k], static_cast<int>(max_eval)));
    errored += !outputs.back().error.is_null();
  }
  ProtocolRunOptions ro;
  ro.assets_dir = assets_dir;
  ro.max_evaluations = static_cast<int>(max_eval);
  ProtocolOutput po = AssembleProtocol(p, ro, outputs, Seconds(Clock::now() - wall_start));
  po.timing["shards"] = json::array();
  std::map<std::size_t, const Shard*> by_index;
  for (const Shard& s : shards) by_index[s.index] = &s;
  for (const auto& [index, s] : by_index) {
    const json t = ParseFileOrNull(fs::path(s->dir) / "timing.json");
    po.timing["shards"].push_back({{"dir", s->dir}, {"wall_s", t.is_object() ? t.value("wall_s", 0.0) : 0.0}});
    if (!t.is_object() || !t.contains("cells")) continue;
    for (const json& c : t["cells"]) {
      const std::size_t k = c.value("cell", specs.size());
      if (k < specs.size()) {
        for (const char* key : {"process_wall_s", "started_s", "skipped"}) {
          if (c.contains(key)) po.timing["cells"][k][key] = c[key];
        }
      }
    }
  }
  WriteAssembledProtocol(out, po);
  if (!quiet) {
    std::cerr << "merged " << shards.size() << " protocol shard(s), " << specs.size() << " cell(s) -> "
              << out.string() << "\n";
  }
  ProtocolJobsResult res;
  res.errored_cells = errored;
  res.exit_code = po.thresholds_met ? kExitOk : kExitFailed;
  res.output = std::move(po);
  return res;
}

}  // namespace irl::runner
