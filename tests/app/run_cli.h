#pragma once
// Runs the duorender binary under test (DUORENDER, set by tests/app/CMakeLists.txt)
// through the shell and collects its exit status and output.
#include <array>
#include <cstdio>
#include <string>

#include <sys/wait.h>

#include "tests/support/temp_dir.h"

namespace duo::test {

struct Outcome {
  int status;          // the exit code, −1 when killed by a signal
  std::string output;  // stdout and stderr together
};

// duorender `args`, after the shell assignments in `environment`.
inline Outcome run(const std::string& args, const std::string& environment = "") {
  const std::string command = environment + " " + std::string(DUORENDER) + " " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buf;
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0;) output.append(buf.data(), n);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

// A CLI test's own folder, the bundled Cornell box, and paths in the folder.
class CliTest : public TempDirTest {
 protected:
  std::string cornell = std::string(DUO_SCENES_DIR) + "/cornell-box.json";
  std::string at(const std::string& name) const { return (dir / name).string(); }
};

}  // namespace duo::test
