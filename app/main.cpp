// duorender: renders one scene with an OpenGL rasterizer and an Embree ray
// tracer, and measures how the two differ.
// Exit codes: 0 ok, 1 a requested threshold failed, 2 bad input or usage, 3 runtime
// failure or images of different sizes (as idiff).
#include <iostream>
#include <vector>

#include "app/commands.h"
#include "common/util/error.h"
#include "common/util/interrupt_cleanup.h"

int main(int argc, char** argv) {
  duo::install_interrupt_cleanup();  // an interrupted write leaves no temporary behind
  CLI::App app{"duorender: the same scene rasterized and ray traced, and how they differ"};
  app.require_subcommand(1);
  const std::vector<duo::app::Subcommand> commands = {
      duo::app::add_render_command(app), duo::app::add_compare_command(app), duo::app::add_report_command(app),
      duo::app::add_bench_command(app), duo::app::add_scenes_command(app), duo::app::add_suite_command(app),
      duo::app::add_info_command(app)};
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
      if (command.cli->parsed()) return command.run();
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
