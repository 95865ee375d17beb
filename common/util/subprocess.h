#pragma once
// Starting a program and waiting for it: the suite's worker processes, the
// scaling bench's one process per configuration, the CLI tests.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

struct rusage;

namespace duo {

// What happens to a started process when this one dies.
enum class ParentDeath {
  ignore,     // it runs on
  // It is sent SIGTERM (Linux PR_SET_PDEATHSIG), even when this process is
  // SIGKILLed. Linux ties it to the *thread* that started it: start it from
  // one that lives as long as the process (the main thread).
  terminate,
};

// Starts argv[0] (a path, not looked up on PATH) with `argv`, the
// environment inherited; its stdout and stderr go to `output` when given
// (created or truncated), else where this process's go. Throws RuntimeFailure
// when the program cannot be started.
pid_t start_process(const std::vector<std::string>& argv, const std::filesystem::path& output = {},
                    ParentDeath on_parent_death = ParentDeath::ignore);

// The executable `program` in the directories of PATH, or empty when none is.
std::filesystem::path find_program(const std::string& program);

// This program's own path (/proc/self/exe), to start more of itself.
// Throws RuntimeFailure when it cannot be read.
std::filesystem::path this_executable();

// Waits for `pid`; returns its wait status, and its resource use in `usage` when given.
int wait_for_process(pid_t pid, struct rusage* usage = nullptr);

// Runs argv to its end with stdout and stderr into `output`: whether it exited
// with 0, and what it printed.
struct ProcessRun {
  int status = 0;      // the wait status
  std::string output;  // stdout and stderr, as written to the file
  bool succeeded() const;
};
ProcessRun run_process(const std::vector<std::string>& argv, const std::filesystem::path& output,
                       struct rusage* usage = nullptr);

}  // namespace duo
