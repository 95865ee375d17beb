#include "common/util/subprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <sstream>

#include "common/util/error.h"
#include "common/util/text_file.h"

extern char** environ;

namespace duo {

pid_t start_process(const std::vector<std::string>& argv, const std::filesystem::path& output) {
  std::vector<std::string> args = argv;
  std::vector<char*> pointers;
  pointers.reserve(args.size() + 1);
  for (std::string& a : args) pointers.push_back(a.data());
  pointers.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  if (!output.empty()) {
    posix_spawn_file_actions_addopen(&files, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&files, 1, 2);
  }
  pid_t pid = 0;
  const int failed = ::posix_spawn(&pid, pointers[0], &files, nullptr, pointers.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (failed) throw RuntimeFailure("cannot start " + args.at(0));
  return pid;
}

std::filesystem::path find_program(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

std::filesystem::path this_executable() {
  std::error_code ec;
  std::filesystem::path path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw RuntimeFailure("cannot find this program's path (/proc/self/exe): " + ec.message());
  return path;
}

int wait_for_process(pid_t pid, struct rusage* usage) {
  int status = 0;
  ::wait4(pid, &status, 0, usage);
  return status;
}

bool ProcessRun::succeeded() const { return WIFEXITED(status) && WEXITSTATUS(status) == 0; }

ProcessRun run_process(const std::vector<std::string>& argv, const std::filesystem::path& output, struct rusage* usage) {
  ProcessRun run;
  run.status = wait_for_process(start_process(argv, output), usage);
  run.output = read_text(output);
  return run;
}

}  // namespace duo
