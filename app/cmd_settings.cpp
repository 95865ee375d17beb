// duorender settings [--backend B | --suite] [--json]: every registered
// setting with its type and range, default, unit and one line of
// documentation, printed from the declarations the readers check values
// against (SettingSpec), so the listing is what --set accepts; with --suite,
// the fields of a suite file instead.
#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "common/util/error.h"
#include "suite/backend.h"

namespace duo::app {
namespace {

struct SettingsArgs {
  std::string backend;
  bool suite = false;
  bool json = false;
};

int run_settings(const SettingsArgs& a) {
  if (a.json) {
    std::puts(suite::settings_listing(a.backend, a.suite).dump(1).c_str());
    return 0;
  }
  for (const auto& [backend, groups] : suite::setting_groups_of(a.backend, a.suite)) {
    std::printf(a.suite ? "== %s ==\n" : "== backend %s ==\n", backend.c_str());
    for (const SettingGroup& g : groups) {
      std::printf("%s: %s\n", g.title.c_str(), g.summary.c_str());
      for (const SettingSpec& s : g.settings) std::printf("  %s", describe(s).c_str());
    }
    std::puts("");
  }
  return 0;
}

}  // namespace

Subcommand add_settings_command(CLI::App& app) {
  auto a = std::make_shared<SettingsArgs>();
  CLI::App* cmd = app.add_subcommand("settings", "List the registered --set settings: type, range, default, unit, "
                                                 "what each does");
  const std::vector<std::string> names = suite::backend_names();
  cmd->add_option("-b,--backend", a->backend, "Only this backend's settings")->check(CLI::IsMember(names));
  cmd->add_flag("--suite", a->suite, "The fields of a suite file instead (suites/*.json)")->excludes("--backend");
  cmd->add_flag("--json", a->json, "As a JSON array of {backend, group, key, accepts, default, required, unit, doc}");
  return {cmd, [a] { return run_settings(*a); }};
}

}  // namespace duo::app
