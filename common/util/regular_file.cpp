#include "common/util/regular_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "common/util/error.h"

namespace duo {
namespace {

// What a stat mode names, for the error: "a FIFO", "a directory", …
const char* kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "a special file";
}

}  // namespace

RegularFile::RegularFile(const std::filesystem::path& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    error_ = errno;
    return;
  }
  // O_NONBLOCK: should a FIFO be swapped in after the stat, opening it
  // returns at once instead of waiting for a writer; fstat then refuses it.
  if (S_ISREG(info.st_mode)) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0 || ::fstat(fd_, &info) != 0) {
      error_ = errno;
      if (fd_ >= 0) ::close(fd_);
      fd_ = -1;
      return;
    }
  }
  mode_ = info.st_mode;
  if (S_ISREG(info.st_mode)) {
    size_ = std::uint64_t(info.st_size);
  } else if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

RegularFile::~RegularFile() {
  if (fd_ >= 0) ::close(fd_);
}

RegularFile::Status RegularFile::status() const {
  if (fd_ >= 0) return Status::open;
  if (error_ == ENOENT) return Status::missing;
  return error_ ? Status::failed : Status::not_regular;
}

std::string RegularFile::why() const {
  switch (status()) {
    case Status::open: return "";
    case Status::missing: return "no such file";
    case Status::not_regular: return std::string(kind(mode_t(mode_))) + ", not a regular file";
    case Status::failed: break;
  }
  return std::strerror(error_);
}

bool RegularFile::read_blocks(const std::function<void(std::span<const unsigned char>)>& take, std::uint64_t limit) {
  constexpr std::size_t kBlock = std::size_t(1) << 20;
  std::vector<unsigned char> block(std::size_t(std::min<std::uint64_t>(kBlock, limit)));
  for (std::uint64_t done = 0; done < limit;) {
    const ssize_t n = ::read(fd_, block.data(), std::size_t(std::min<std::uint64_t>(block.size(), limit - done)));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n == 0;
    done += std::uint64_t(n);
    take(std::span<const unsigned char>(block.data(), std::size_t(n)));
  }
  return true;
}

std::vector<unsigned char> read_regular_file(const std::filesystem::path& path,
                                             const std::function<void(std::uint64_t)>& admit,
                                             const std::function<void(std::span<const unsigned char>)>& on_read) {
  RegularFile file(path);
  if (file.status() != RegularFile::Status::open) throw InputError(path.string() + ": " + file.why());
  if (admit) admit(file.size());
  // Reserved, then filled a block at a time: a read stopped early touches no
  // more pages than it read.
  std::vector<unsigned char> bytes;
  bytes.reserve(file.size());
  const bool ok = file.read_blocks(
      [&](std::span<const unsigned char> block) {
        bytes.insert(bytes.end(), block.begin(), block.end());
        if (on_read) on_read(bytes);
      },
      file.size());
  if (!ok) throw InputError(path.string() + ": " + std::strerror(errno));
  return bytes;
}

}  // namespace duo
