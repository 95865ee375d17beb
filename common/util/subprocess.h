#pragma once
// Starting a program and waiting for it: the suite's worker processes, the
// scaling bench's one process per configuration, the CLI tests.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

struct rusage;

namespace duo {

// Starts argv[0] (a path, not looked up on PATH) with `argv`, the
// environment inherited; its stdout and stderr go to `output` when given
// (created or truncated), else where this process's go. Throws RuntimeFailure
// when the program cannot be started.
pid_t start_process(const std::vector<std::string>& argv, const std::filesystem::path& output = {});

// This program's own path (/proc/self/exe), to start more of itself.
// Throws RuntimeFailure when it cannot be read.
std::filesystem::path this_executable();

// Waits for `pid`; returns its wait status, and its resource use in `usage` when given.
int wait_for_process(pid_t pid, struct rusage* usage = nullptr);

}  // namespace duo
