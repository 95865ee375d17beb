#include "common/scene/side_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>

#include "common/util/error.h"
#include "common/util/resource_limits.h"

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

// Closes the descriptor on every way out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::vector<unsigned char> read_side_file(const std::filesystem::path& path, std::uint64_t held,
                                          const std::function<void(std::span<const unsigned char>)>& on_read) {
  const std::string name = path.string();
  // O_NONBLOCK: opening a FIFO with no writer returns at once instead of
  // waiting for one; fstat then refuses it.
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0)
    throw InputError(name + ": " + (errno == ENOENT ? std::string("no such file") : std::strerror(errno)));
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) throw InputError(name + ": " + std::strerror(errno));
  if (!S_ISREG(info.st_mode)) throw InputError(name + ": " + kind(info.st_mode) + ", not a regular file");
  const auto size = std::uint64_t(info.st_size);
  require_memory(name + (held ? " (with the files read before it)" : ""), held + size);

  // Reserved, then grown a block at a time: a read stopped early touches no
  // more pages than it read. Never past the size fstat gave, so a file that
  // grows while it is read is not followed past what the cap allowed.
  constexpr std::size_t kBlock = std::size_t(1) << 20;
  std::vector<unsigned char> bytes;
  bytes.reserve(size);
  while (bytes.size() < size) {
    const std::size_t done = bytes.size();
    bytes.resize(done + std::min<std::uint64_t>(kBlock, size - done));
    const ssize_t n = ::read(file.fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) {
      bytes.resize(done);
      continue;
    }
    if (n < 0) throw InputError(name + ": " + std::strerror(errno));
    bytes.resize(done + std::size_t(n));
    if (n == 0) break;  // shrank while read
    if (on_read) on_read(bytes);
  }
  return bytes;
}

}  // namespace duo
