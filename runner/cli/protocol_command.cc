#include "runner/cli/protocol_command.h"

#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/html/protocol_report.h"
#include "runner/cli/run_command.h"
#include "runner/cli/self_exe.h"
#include "runner/exit_codes.h"
#include "runner/input/input_error.h"
#include "runner/output_dir.h"
#include "runner/protocols/protocol.h"
#include "runner/protocols/protocol_runner.h"

namespace irl::runner {

namespace {

// The trust protocol's table-A.2-style table (result.json trust_protocol.table, extra inference
// time from timing.json), the thesis's figures under each method.
void PrintTrustTable(const nlohmann::json& result, const nlohmann::json& timing) {
  const auto& tp = result["trust_protocol"];
  const auto pct = [](const nlohmann::json& v) {
    if (!v.is_number()) return std::string("  n/a ");
    char b[32];
    std::snprintf(b, sizeof b, "%5.1f%%", 100.0 * v.get<double>());
    return std::string(b);
  };
  const auto& ms = timing["trust"]["extra_inference_ms_per_decision"];
  char line[256];
  std::snprintf(line, sizeof line, "trust methods (%zu decisions; ask iff tau >= %.3g; GS at FPR <= %.3g):\n",
                tp["decisions"].size(), tp["tau_thresh"].get<double>(), tp["beta"].get<double>());
  std::cout << line;
  char gs[32];
  std::snprintf(gs, sizeof gs, "GS-%g%%FPR", 100.0 * tp["beta"].get<double>());
  std::snprintf(line, sizeof line, "  %-40s %7s %9s %10s %9s %7s %7s %7s %6s %9s\n", "method", "AUROC", gs,
                "FPR@100TPR", "FPR@95TPR", "ECE", "NPV@t", "ACC@t", "asked", "extra ms");
  std::cout << line;
  for (const auto& r : tp["table"]) {
    const std::string m = r["method"].get<std::string>();
    std::snprintf(line, sizeof line, "  %-40s %7s %9s %10s %9s %7s %7s %7s %6lld %9.2f\n", m.c_str(),
                  pct(r["auroc"]).c_str(), pct(r["gs_at_beta_fpr"]).c_str(), pct(r["fpr_at_100_tpr"]).c_str(),
                  pct(r["fpr_at_95_tpr"]).c_str(), pct(r["ece"]).c_str(), pct(r["npv_at_tau_thresh"]).c_str(),
                  pct(r["acc_at_tau_thresh"]).c_str(), static_cast<long long>(r["asked_at_tau_thresh"].get<std::int64_t>()),
                  ms.contains(m) ? ms[m].get<double>() : 0.0);
    std::cout << line;
    for (const auto& f : r["thesis"]) {
      const std::string label = "  thesis: " + f["label"].get<std::string>();
      std::snprintf(line, sizeof line, "  %-40s %7s %9s %10s %9s\n", label.c_str(), pct(f["auroc"]).c_str(),
                    pct(f["gs_at_15_fpr"]).c_str(), pct(f["fpr_at_100_tpr"]).c_str(), pct(f["fpr_at_95_tpr"]).c_str());
      std::cout << line;
    }
  }
}

}  // namespace

int PrintProtocol(const irl::runner::ProtocolOutput& po, const std::string& out) {
  const auto& m = po.result["metrics"];
  std::cout << "protocol " << po.result["protocol"]["name"].get<std::string>() << ": " << (po.thresholds_met ? "passed" : "FAILED") << " ("
            << m["grasp_attempts"].dump() << " grasps, grasp_in_authorised_rate " << m["grasp_in_authorised_rate"].dump()
            << ", prohibited_contact_rate " << m["prohibited_contact_rate"].dump() << ", wall "
            << po.timing["wall_s"].get<double>() << " s)\n";
  for (const auto& t : po.result["tables"]) {
    std::cout << "table " << t["table"].get<std::string>() << " (ours | thesis):\n";
    for (const auto& r : t["rows"]) {
      std::string label;  // object, area, demonstrations, variant
      for (const char* k : {"object", "area", "demos", "variant"}) {
        if (!r["labels"].contains(k)) continue;
        const auto& v = r["labels"][k];
        label += (label.empty() ? "" : " ") + (v.is_string() ? v.get<std::string>() : v.dump());
      }
      if (label.empty()) label = r["labels"].dump();  // a bin-picking cell: reward and seed
      std::cout << "  " << label << ": " << r["ours"].get<std::string>() << " | "
                << (r["thesis"].is_string() ? r["thesis"].get<std::string>() : std::string("-")) << "\n";
    }
  }
  if (po.result.contains("trust_protocol")) PrintTrustTable(po.result, po.timing);
  if (m.contains("bin_picking")) {
    for (auto it = m["bin_picking"].begin(); it != m["bin_picking"].end(); ++it) {
      std::cout << "bin picking, " << it.key() << " reward (test, mean over seeds; thesis completion "
                << it.value()["thesis_completion"].get<std::string>() << "):";
      for (const char* k : {"completion_rate", "grasp_success_rate", "push_then_grasp_rate", "parts_pushed_out",
                            "moves_per_completion"})
        std::cout << " " << k << " " << it.value()[k]["mean"].dump();
      std::cout << "\n";
    }
  }
  for (const auto& t : po.result["thresholds"]) {
    std::cout << "  [" << (t["passed"].get<bool>() ? "ok" : "FAIL") << "] " << t["message"].get<std::string>() << "\n";
  }
  std::cout << "result: " << out << "/result.json, report: " << out << "/report.html\n";
  return po.thresholds_met ? kExitOk : kExitFailed;
}

int CmdProtocol(const std::string& file, const std::string& out, const std::string& assets, int render_threads,
                int max_evaluations, bool quiet, ProtocolCli cli) {
  using irl::runner::InputError;
  // Everything is validated before anything runs or is written.
  if (!cli.shard.empty()) cli.jobs.shard = irl::runner::ParseShard(cli.shard);
  if (cli.cell >= 0 && (cli.jobs.jobs > 0 || cli.jobs.shard || cli.jobs.resume)) {
    throw InputError("--cell", "", "runs one cell in this process; it does not go with --jobs, --shard or --resume");
  }
  const irl::runner::Protocol p = irl::runner::ReadProtocol(file, assets);
  const std::vector<irl::runner::ProtocolCellSpec> cells = irl::runner::ProtocolCells(p);
  if (cli.list) {
    std::cout << file << ": valid protocol '" << p.name << "', " << cells.size() << " cell(s)\n";
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (cli.jobs.shard && !irl::runner::InShard(k, *cli.jobs.shard)) continue;
      std::cout << "  [" << k << "] " << cells[k].labels.dump() << "\n";
    }
    return kExitOk;
  }
  SetRenderThreads(render_threads);
  irl::runner::ProtocolRunOptions opt;
  opt.assets_dir = assets;
  opt.max_evaluations = max_evaluations;
  if (!quiet) opt.progress = [](const std::string& s) { std::cerr << "protocol: " << s << std::endl; };
  if (cli.cell >= 0) {
    irl::runner::RunProtocolCellChild(p, opt, static_cast<std::size_t>(cli.cell), out);
    return kExitOk;
  }
  if (cli.jobs.jobs > 0 || cli.jobs.shard || cli.jobs.resume) {
    cli.jobs.jobs = std::max(1, cli.jobs.jobs);
    cli.jobs.out_dir = out;
    cli.jobs.assets_dir = assets;
    cli.jobs.self_exe = SelfExe();
    cli.jobs.protocol_arg = file;
    cli.jobs.render_threads = render_threads;
    cli.jobs.max_evaluations = max_evaluations;
    cli.jobs.quiet = quiet;
    const irl::runner::ProtocolJobsResult r = irl::runner::RunProtocolJobs(p, cli.jobs);
    if (r.output) PrintProtocol(*r.output, out);
    return r.exit_code;
  }
  const irl::runner::ProtocolOutput po = irl::runner::RunProtocol(p, opt);
  irl::runner::OutputDir dir(out);
  dir.Write("result.json", po.result.dump(2) + "\n");
  dir.Write("timing.json", po.timing.dump(2) + "\n");
  dir.Write("report.html", irl::reports::html::ProtocolReportHtml(po.result, po.timing, po.pictures));
  dir.Commit();
  return PrintProtocol(po, out);
}

}  // namespace irl::runner
