#pragma once
// Nothing half-written on SIGINT, SIGTERM or SIGHUP: every output is written
// under a temporary name (atomic_file.h) that a PendingOutput registers while
// it exists; install_interrupt_cleanup()'s handler removes every registered
// file, then lets the signal end the process as it would have. (SIGKILL
// cannot be caught: it may leave a hidden .<name>.tmp<pid>, never a partial
// file under the output's own name.)
#include <filesystem>

namespace duo {

// Once, early in main.
void install_interrupt_cleanup();

// Registers `temporary` for removal on interruption while this lives.
class PendingOutput {
 public:
  explicit PendingOutput(const std::filesystem::path& temporary);
  ~PendingOutput();
  PendingOutput(const PendingOutput&) = delete;
  PendingOutput& operator=(const PendingOutput&) = delete;

 private:
  int slot_ = -1;  // -1: the table was full (the file is then only removed on ordinary failure)
};

}  // namespace duo
