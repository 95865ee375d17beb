#include "common/util/subprocess.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "common/util/error.h"
#include "common/util/text_file.h"

extern char** environ;

namespace duo {

namespace {

// In the child: sends errno up the status pipe (start_process throws it) and ends.
[[noreturn]] void child_fails(int status_fd) {
  const int error = errno;
  [[maybe_unused]] const ssize_t n = ::write(status_fd, &error, sizeof error);
  ::_exit(127);
}

}  // namespace

// fork and exec rather than posix_spawn, which runs no code in the child: the
// parent-death signal must be set there. Between fork and exec the child may
// make only async-signal-safe calls (another thread may hold malloc's lock),
// so everything it needs is made before the fork.
pid_t start_process(const std::vector<std::string>& argv, const std::filesystem::path& output,
                    ParentDeath on_parent_death) {
  std::vector<std::string> args = argv;
  std::vector<char*> pointers;
  pointers.reserve(args.size() + 1);
  for (std::string& a : args) pointers.push_back(a.data());
  pointers.push_back(nullptr);
  const char* const output_path = output.empty() ? nullptr : output.c_str();
  const pid_t parent = ::getpid();
  int status[2];  // close-on-exec: the parent reads 0 bytes when the exec succeeded, else the child's errno
  if (::pipe2(status, O_CLOEXEC) != 0) throw RuntimeFailure("cannot start " + args.at(0) + ": " + std::strerror(errno));
  // Signals stay blocked across the fork: the child must not run this
  // process's handlers (interrupt_cleanup.h's would signal its siblings and
  // remove this process's temporaries). It resets them, as exec would anyway.
  sigset_t all, old;
  sigfillset(&all);
  ::pthread_sigmask(SIG_SETMASK, &all, &old);
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (int s = 1; s < NSIG; ++s) {
      struct sigaction a {};
      if (::sigaction(s, nullptr, &a) == 0 && a.sa_handler != SIG_IGN && a.sa_handler != SIG_DFL) {
        a.sa_handler = SIG_DFL;
        a.sa_flags = 0;
        ::sigaction(s, &a, nullptr);
      }
    }
    if (output_path) {
      const int fd = ::open(output_path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
      if (fd < 0 || ::dup2(fd, 1) < 0 || ::dup2(1, 2) < 0) child_fails(status[1]);
    }
    if (on_parent_death == ParentDeath::terminate) {
      if (::prctl(PR_SET_PDEATHSIG, SIGTERM) != 0) child_fails(status[1]);
      // A parent that died before the prctl sends nothing: the child was reparented, so it ends here.
      if (::getppid() != parent) ::_exit(128 + SIGTERM);
    }
    ::sigprocmask(SIG_SETMASK, &old, nullptr);
    ::execve(pointers[0], pointers.data(), environ);
    child_fails(status[1]);
  }
  int error = errno;  // fork's, when it failed
  ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
  ::close(status[1]);
  ssize_t n = 0;
  while (pid > 0 && (n = ::read(status[0], &error, sizeof error)) < 0 && errno == EINTR) {
  }
  ::close(status[0]);
  if (pid > 0 && n != ssize_t(sizeof error)) return pid;
  if (pid > 0) ::waitpid(pid, nullptr, 0);  // the child that could not exec
  throw RuntimeFailure("cannot start " + args.at(0) + ": " + std::strerror(error));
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
