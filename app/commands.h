#pragma once
// Subcommands of the duorender CLI: each registers its options on the app and
// returns them with the function that runs it (returning the process exit code).
#include <functional>

#include <CLI/CLI.hpp>

namespace duo::app {

struct Subcommand {
  CLI::App* cli;
  std::function<int()> run;
};

Subcommand add_render_command(CLI::App& app);
Subcommand add_compare_command(CLI::App& app);
Subcommand add_report_command(CLI::App& app);
Subcommand add_bench_command(CLI::App& app);
Subcommand add_scenes_command(CLI::App& app);
Subcommand add_suite_command(CLI::App& app);
Subcommand add_info_command(CLI::App& app);
Subcommand add_settings_command(CLI::App& app);
Subcommand add_serve_command(CLI::App& app);

}  // namespace duo::app
