#pragma once
// Nothing half-written on SIGINT, SIGTERM or SIGHUP: every output is written
// under a temporary name (atomic_file.h) that a PendingOutput registers while
// it exists; install_interrupt_cleanup()'s handler removes every registered
// file, then lets the signal end the process as it would have. (SIGKILL
// cannot be caught: it may leave a hidden .<name>.tmp<pid>, never a partial
// file under the output's own name.) The handler also passes the signal on to
// every child registered by a ForwardedInterrupt, so a suite's worker
// processes end with it, each removing its own temporaries.
#include <sys/types.h>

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

// Defers an interrupting signal's handling, in any thread, until this ends:
// start a child and make its ForwardedInterrupt under one, so a signal that
// comes between the two still reaches the child.
class DeferredInterrupts {
 public:
  DeferredInterrupts();
  ~DeferredInterrupts();
  DeferredInterrupts(const DeferredInterrupts&) = delete;
  DeferredInterrupts& operator=(const DeferredInterrupts&) = delete;
};

// Passes an interrupting signal on to `child` while this lives (not movable:
// keep it where it was made, e.g. in a std::deque).
class ForwardedInterrupt {
 public:
  explicit ForwardedInterrupt(pid_t child);
  ~ForwardedInterrupt();
  ForwardedInterrupt(const ForwardedInterrupt&) = delete;
  ForwardedInterrupt& operator=(const ForwardedInterrupt&) = delete;

 private:
  int slot_ = -1;  // -1: the table was full (the child then only sees signals sent to its process group)
};

}  // namespace duo
