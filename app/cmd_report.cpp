// duorender report RUN_DIR: one HTML page over every comparison in a folder.
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "common/report/folder_report.h"
#include "common/util/atomic_file.h"

namespace duo::app {
namespace {

namespace fs = std::filesystem;

int run_report(const std::string& run_dir, const std::string& output) {
  if (!output.empty()) prepare_output(output);
  const FolderReport report = folder_report(run_dir);
  const fs::path out = output.empty() ? fs::path(run_dir) / "report.html" : fs::path(output);
  write_text_atomically(out, report.html);
  std::cout << "report: " << out.string() << " (" << report.comparisons << " comparisons)\n";
  return 0;
}

}  // namespace

Subcommand add_report_command(CLI::App& app) {
  auto run_dir = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("report", "Write one HTML report over the comparisons in a folder");
  cmd->add_option("run_dir", *run_dir, "Folder holding compare.json files (duorender compare --json)")->required();
  cmd->add_option("-o,--output", *output, "The HTML file (default RUN_DIR/report.html)");
  return {cmd, [run_dir, output] { return run_report(*run_dir, *output); }};
}

}  // namespace duo::app
