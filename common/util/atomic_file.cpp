#include "common/util/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>

#include "common/util/error.h"
#include "common/util/interrupt_cleanup.h"

namespace duo {
namespace fs = std::filesystem;
namespace {

std::string reason(int error) { return std::strerror(error); }

// Every byte, through short writes and signals; false with errno set on failure.
bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    bytes.remove_prefix(std::size_t(n));
  }
  return true;
}

// A file descriptor closed on every path out; close()'s own error is checked by finish().
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  bool finish() {
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd) == 0;
  }

 private:
  int fd_;
};

// The output a temporary's name stands for and its writer's pid, or pid -1
// for any other name: .<name>.tmp<pid>, <name> not empty, <pid> 1 to 9 digits.
struct TemporaryName {
  std::string_view output;
  pid_t pid = -1;
};

TemporaryName parse_temporary(std::string_view name) {
  const std::size_t tmp = name.rfind(".tmp");
  if (name.empty() || name[0] != '.' || tmp == std::string_view::npos || tmp < 2) return {};
  const std::string_view pid = name.substr(tmp + 4);
  if (pid.empty() || pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string_view::npos) return {};
  return {name.substr(1, tmp - 1), pid_t(std::stol(std::string(pid)))};
}

// This output's temporaries left by killed writers.
void remove_stale_temporaries(const fs::path& path) {
  const std::string output = path.filename().string();
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(path.parent_path().empty() ? "." : path.parent_path(), ec))
    if (is_stale_temporary(e, output)) fs::remove(e.path(), ec);
}

void fail(const fs::path& path, const std::string& what, int error) {
  throw RuntimeFailure(path.string() + ": " + what + ": " + reason(error));
}

}  // namespace

fs::path temporary_path_for(const fs::path& path) {
  std::string name = path.filename().string();
  name.insert(name.begin(), '.');
  name += ".tmp";
  name += std::to_string(::getpid());
  return path.parent_path() / name;
}

bool is_stale_temporary(const fs::directory_entry& entry, std::string_view of) {
  const std::string name = entry.path().filename().string();
  const TemporaryName temporary = parse_temporary(name);
  if (temporary.pid <= 0 || (!of.empty() && temporary.output != of)) return false;
  std::error_code ec;
  if (entry.symlink_status(ec).type() != fs::file_type::regular) return false;
  // kill(pid, 0) fails with ESRCH only when no such process exists; EPERM means it lives.
  return ::kill(temporary.pid, 0) != 0 && errno == ESRCH;
}

void prepare_output(const fs::path& path, std::span<const fs::path> inputs) {
  std::error_code ec;
  if (path.empty()) throw InputError("an output path is empty");
  if (fs::is_directory(path, ec)) throw InputError(path.string() + ": is a directory, not an output file");
  for (const fs::path& input : inputs)
    if (fs::exists(path, ec) && fs::equivalent(path, input, ec))
      throw InputError(path.string() + ": is also an input of this command (" + input.string() +
                       "); writing it would destroy what is being read");
  const fs::path parent = path.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    fs::create_directories(parent, ec);
    if (ec) throw InputError(path.string() + ": cannot create its folder " + parent.string() + ": " + ec.message());
  }
}

bool CheckedFile::pwrite(const void* data, std::size_t size, std::uint64_t offset) {
  if (error_) return false;
  if (fd_ < 0) {
    if (memory_.size() < offset + size) memory_.resize(offset + size);
    std::memcpy(memory_.data() + offset, data, size);
  } else {
    for (std::size_t done = 0; done < size;) {
      const ssize_t n = ::pwrite(fd_, static_cast<const char*>(data) + done, size - done, off_t(offset + done));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        error_ = n == 0 ? EIO : errno;
        return false;
      }
      done += std::size_t(n);
    }
  }
  size_ = std::max(size_, offset + size);
  return true;
}

void write_file_atomically(const fs::path& path, const std::function<void(CheckedFile&)>& writer) {
  CheckedFile file;
  struct stat target {};
  if (::stat(path.c_str(), &target) == 0 && !S_ISREG(target.st_mode)) {
    if (S_ISDIR(target.st_mode)) throw RuntimeFailure(path.string() + ": is a directory, not an output file");
    writer(file);  // into memory: a FIFO cannot seek back
    Fd out(::open(path.c_str(), O_WRONLY | O_CLOEXEC));  // a FIFO or device: written in place
    if (out.get() < 0) fail(path, "cannot open", errno);
    if (!write_all(out.get(), {file.memory_.data(), file.memory_.size()})) fail(path, "cannot write", errno);
    if (!out.finish()) fail(path, "cannot write", errno);
    return;
  }
  remove_stale_temporaries(path);
  const fs::path tmp = temporary_path_for(path);
  const PendingOutput pending(tmp);
  Fd out(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666));
  if (out.get() < 0) fail(path, "cannot create " + tmp.filename().string() + " beside it", errno);
  std::error_code ignored;
  file.fd_ = out.get();
  try {
    writer(file);
  } catch (...) {
    fs::remove(tmp, ignored);
    throw;
  }
  // fsync before the rename: otherwise a crash can leave the new name on an empty file.
  if (file.error_ || ::fsync(out.get()) != 0 || !out.finish()) {
    const int error = file.error_ ? file.error_ : errno;
    fs::remove(tmp, ignored);
    fail(path, "cannot write", error);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    fs::remove(tmp, ignored);
    fail(path, "cannot rename the written file into place", error);
  }
  // The rename itself is durable once the folder is synced (POSIX fsync on a directory).
  Fd dir(::open(path.parent_path().empty() ? "." : path.parent_path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (dir.get() >= 0) ::fsync(dir.get());
}

void write_text_atomically(const fs::path& path, std::string_view bytes) {
  write_file_atomically(path, [&](CheckedFile& file) { file.pwrite(bytes.data(), bytes.size(), 0); });
}

void write_bytes_atomically(const fs::path& path, std::span<const std::uint8_t> bytes) {
  write_text_atomically(path, {reinterpret_cast<const char*>(bytes.data()), bytes.size()});
}

}  // namespace duo
