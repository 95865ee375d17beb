// duorender scenes [DIR]: every scene file in a folder with its name, purpose and
// the artefacts it exercises, as the scene files themselves state them.
#include <algorithm>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"

namespace duo::app {
namespace {

namespace fs = std::filesystem;

int run_scenes(const std::string& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir + ": not a directory");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  if (files.empty()) throw InputError(dir + ": no scene files (*.json) in it");
  std::sort(files.begin(), files.end());

  // Each file is loaded in full (not just its header) so the listing also proves it
  // loads; a bad file is reported and the rest still listed.
  int failed = 0;
  for (const fs::path& file : files) {
    try {
      const Scene scene = load_scene(file);
      std::cout << file.stem().string() << "  (" << file.filename().string() << ")\n";
      std::cout << "  purpose: " << (scene.purpose.empty() ? "(none given)" : scene.purpose) << "\n";
      std::cout << "  exercises:";
      if (scene.exercises.empty()) std::cout << " (none given)";
      for (std::size_t i = 0; i < scene.exercises.size(); ++i) std::cout << (i ? ", " : " ") << scene.exercises[i];
      std::cout << "\n";
    } catch (const InputError& e) {
      ++failed;
      const std::string what = e.what();
      // The loader's messages start with the file; say which file if one does not.
      const std::string named = what.find(file.string()) == std::string::npos ? file.string() + ": " + what : what;
      std::cout << std::flush;
      std::cerr << "duorender: error: " << named << "\n";
    }
  }
  if (failed) {
    std::cerr << "duorender: " << failed << " of " << files.size() << " scene files in " << dir << " failed to load\n";
    return InputError::exit_code;
  }
  return 0;
}

}  // namespace

Subcommand add_scenes_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>(DUO_SCENES_DIR);
  CLI::App* cmd = app.add_subcommand("scenes", "List the scene files in a folder with their purpose and what they exercise");
  cmd->add_option("dir", *dir, "Folder of scene files (default: the bundled scenes, " DUO_SCENES_DIR ")");
  return {cmd, [dir] { return run_scenes(*dir); }};
}

}  // namespace duo::app
