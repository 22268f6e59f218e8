#include "runner/cli/compare_command.h"

#include <iostream>
#include <stdexcept>

#include "runner/compare/compare.h"
#include "runner/compare/tolerance.h"
#include "runner/input/input_error.h"
#include "runner/output_dir.h"

namespace irl::runner {

CLI::App* AddCompareCommand(CLI::App& app, CompareCliArgs* args) {
  CLI::App* cmd = app.add_subcommand(
      "compare", "compare two result folders of the same kind (episode, suite, protocol): per metric base, new, "
                 "delta, verdict; writes compare.json, compare.html, junit.xml");
  cmd->add_option("base", args->base_dir, "BASE result folder (the reference run)")->required();
  cmd->add_option("new", args->new_dir, "NEW result folder (the run to judge)")->required();
  cmd->add_option("--out", args->out_dir, "output folder for compare.json, compare.html, junit.xml (replaced atomically)");
  cmd->add_option("--tolerance", args->tolerance_file,
                  "tolerance file (JSON: metrics / entries -> \"exact\" | \"noise\" | \"ignore\" | number)");
  cmd->add_flag("--expect-identical", args->expect_identical,
                "also require every result.json and *.rec to be byte-identical (exit 1 naming the first difference)");
  cmd->add_flag("--quiet", args->quiet, "print only the totals line");
  return cmd;
}

int RunCompareCommand(const CompareCliArgs& args) {
  try {
    compare::CompareOptions opt;
    opt.base_dir = args.base_dir;
    opt.new_dir = args.new_dir;
    opt.expect_identical = args.expect_identical;
    if (!args.tolerance_file.empty()) opt.tolerances = compare::ReadTolerances(args.tolerance_file);
    const compare::Comparison c = compare::Compare(opt);
    if (!args.out_dir.empty()) {
      OutputDir dir(args.out_dir);
      dir.Write("compare.json", compare::CompareJson(c));
      dir.Write("compare.html", compare::CompareHtml(c));
      dir.Write("junit.xml", compare::CompareJunitXml(c));
      dir.Commit();
    }
    const std::string summary = compare::CompareSummary(c);
    if (args.quiet) {
      std::cout << summary.substr(summary.rfind('\n', summary.size() - 2) + 1);
    } else {
      std::cout << summary;
    }
    if (!args.out_dir.empty()) std::cout << "compare: " << args.out_dir << "/compare.html\n";
    return c.regressed() ? 1 : 0;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::runtime_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace irl::runner
