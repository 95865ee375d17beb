// duorender: renders one scene with an OpenGL rasterizer and an Embree ray
// tracer, and measures how the two differ.
// Exit codes: 0 ok, 1 a requested threshold failed, 2 bad input or usage, 3 runtime
// failure or images of different sizes (as idiff).
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.h"
#include "common/util/error.h"
#include "common/util/interrupt_cleanup.h"
#include "common/util/nearest_name.h"

namespace {

// An unknown subcommand or flag, named with the nearest known one. CLI11 reports
// these only after its own checks ("A subcommand is required", "--backend is
// required"), which hide the typo that caused them.
std::optional<std::string> unknown_argument(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return std::nullopt;  // --help and the like: CLI11's
  const std::string command = argv[1];
  const CLI::App* sub = nullptr;
  std::vector<std::string> names;
  std::string list;
  for (const CLI::App* candidate : app.get_subcommands({})) {
    names.push_back(candidate->get_name());
    list += (list.empty() ? "" : ", ") + names.back();
    if (names.back() == command) sub = candidate;
  }
  if (!sub) return "unknown command '" + command + "'" + duo::did_you_mean(command, names) + "; commands: " + list;
  std::vector<std::string> flags;
  for (const CLI::Option* o : sub->get_options()) {
    for (const std::string& l : o->get_lnames()) flags.push_back("--" + l);
    for (const std::string& n : o->get_snames()) flags.push_back("-" + n);
  }
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;  // what follows is positional
    if (arg.size() < 2 || arg[0] != '-') continue;
    char* end = nullptr;
    std::strtod(arg.c_str(), &end);
    if (*end == '\0') continue;  // a negative number is a value
    const std::string flag = arg.rfind("--", 0) == 0 ? arg.substr(0, arg.find('=')) : arg.substr(0, 2);
    if (std::find(flags.begin(), flags.end(), flag) == flags.end())
      return command + ": unknown option " + flag + duo::did_you_mean(flag, flags) + " (duorender " + command + " --help)";
  }
  return std::nullopt;
}

// Whatever a command printed reached stdout: a full disk or a closed pipe there
// is a failure, not a silent exit 0 (coreutils' close_stdout).
int checked_stdout(int status) {
  std::cout.flush();
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
    std::cerr << "duorender: failed: stdout: cannot write: " << std::strerror(errno) << "\n";
    return duo::RuntimeFailure::exit_code;
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  duo::install_interrupt_cleanup();  // an interrupted write leaves no temporary behind
  CLI::App app{"duorender: the same scene rasterized and ray traced, and how they differ"};
  app.require_subcommand(1);
  const std::vector<duo::app::Subcommand> commands = {
      duo::app::add_render_command(app), duo::app::add_compare_command(app), duo::app::add_report_command(app),
      duo::app::add_bench_command(app), duo::app::add_scenes_command(app), duo::app::add_suite_command(app),
      duo::app::add_info_command(app), duo::app::add_settings_command(app), duo::app::add_serve_command(app)};
  if (const auto unknown = unknown_argument(app, argc, argv)) {
    std::cerr << "duorender: error: " << *unknown << "\n";
    return duo::InputError::exit_code;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return duo::InputError::exit_code;
  }
  try {
    for (const duo::app::Subcommand& command : commands)
      if (command.cli->parsed()) return checked_stdout(command.run());
  } catch (const duo::SizeMismatchError& e) {
    std::cerr << "duorender: error: " << e.what() << "\n";
    return duo::SizeMismatchError::exit_code;
  } catch (const duo::InputError& e) {
    std::cerr << "duorender: error: " << e.what() << "\n";
    return duo::InputError::exit_code;
  } catch (const duo::RuntimeFailure& e) {
    std::cerr << "duorender: failed: " << e.what() << "\n";
    return duo::RuntimeFailure::exit_code;
  } catch (const std::exception& e) {
    std::cerr << "duorender: failed: " << e.what() << "\n";
    return duo::RuntimeFailure::exit_code;
  }
  return duo::InputError::exit_code;
}
