#include "suite/run_files.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

#include "common/util/error.h"
#include "suite/content_hash.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;

// Opens a regular file for reading: stat first, so a FIFO or a device is never
// opened; O_NONBLOCK and fstat in case it was swapped in between. -1 with
// `why` set when it is missing ("missing") or no regular file.
int open_regular(const fs::path& path, struct stat& st, std::string& why) {
  if (::stat(path.c_str(), &st) != 0) {
    why = errno == ENOENT ? "missing" : std::strerror(errno);
    return -1;
  }
  const int fd = S_ISREG(st.st_mode) ? ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC) : -1;
  if (fd >= 0 && ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) return fd;
  if (fd >= 0) ::close(fd);
  why = "not a regular file";
  return -1;
}

// Reads fd to its end in chunks, handing each to `take`; false on a read error.
template <class Take>
bool read_chunks(int fd, Take take) {
  std::vector<char> buf(std::size_t(1) << 16);
  for (;;) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n == 0;
    take(buf.data(), std::size_t(n));
  }
}

// The XXH3 of an open file, streamed; empty on a read error.
std::string hash_fd(int fd) {
  ContentHash h;
  const bool ok = read_chunks(fd, [&](const char* p, std::size_t n) { h.bytes(p, n); });
  ::close(fd);
  return ok ? h.hex() : std::string();
}

// The pid of a temporary named .<name>.tmp<pid> (atomic_file.h's pattern), or -1.
pid_t temporary_pid(const std::string& name) {
  const std::size_t tmp = name.rfind(".tmp");
  if (name.size() < 2 || name[0] != '.' || tmp == std::string::npos || tmp < 2) return -1;
  const std::string pid = name.substr(tmp + 4);
  if (pid.empty() || pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string::npos) return -1;
  return pid_t(std::stol(pid));
}

}  // namespace

FileDigest digest_bytes(std::string_view bytes) {
  return {bytes.size(), ContentHash().bytes(bytes.data(), bytes.size()).hex()};
}

void check_job_id(const std::string& id, const std::string& where) {
  const bool ok = !id.empty() && id.size() <= 128 && id[0] != '.' &&
                  std::all_of(id.begin(), id.end(), [](char c) {
                    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                           c == '_' || c == '.';
                  });
  if (!ok)
    throw InputError(where + ": '" + id + "' is not a job id (letters, digits, '-', '_' and '.', not first '.')");
}

fs::path relative_run_path(const std::string& text, const std::string& where) {
  const auto refuse = [&](const std::string& why) {
    return InputError(where + ": '" + text + "' " + why + "; a run directory names only files inside it");
  };
  if (text.empty() || text.find('\0') != std::string::npos) throw refuse("is not a path");
  if (text[0] == '/') throw refuse("is an absolute path");
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t slash = std::min(text.find('/', start), text.size());
    const std::string part = text.substr(start, slash - start);
    if (part.empty() || part == "." || part == "..") throw refuse("has a '" + part + "' component");
    start = slash + 1;
  }
  return text;
}

fs::path inside(const fs::path& root, const fs::path& relative, const std::string& where) {
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(root, ec);
  const fs::path full = ec ? fs::path() : fs::weakly_canonical(base / relative, ec);
  if (ec) throw InputError(where + ": " + relative.string() + ": " + ec.message());
  if (std::mismatch(base.begin(), base.end(), full.begin(), full.end()).first != base.end())
    throw InputError(where + ": " + relative.string() + " leads outside " + root.string() + " (through a link)");
  return full;
}

std::optional<std::string> read_bounded(const fs::path& path, std::uintmax_t max_bytes, const std::string& where) {
  struct stat st {};
  std::string why;
  const int fd = open_regular(path, st, why);
  if (fd < 0 && why == "missing") return std::nullopt;
  if (fd < 0) throw InputError(where + ": " + path.string() + ": " + why);
  if (std::uintmax_t(st.st_size) > max_bytes) {
    ::close(fd);
    throw InputError(where + ": " + path.string() + ": " + std::to_string(st.st_size) + " bytes, more than the " +
                     std::to_string(max_bytes) + " allowed");
  }
  std::string bytes;
  const bool ok = read_chunks(fd, [&](const char* p, std::size_t n) { bytes.append(p, n); });
  ::close(fd);
  if (!ok) throw InputError(where + ": " + path.string() + ": cannot read: " + std::strerror(errno));
  return bytes;
}

std::string digest_mismatch(const fs::path& path, const FileDigest& want) {
  struct stat st {};
  std::string why;
  const int fd = open_regular(path, st, why);
  if (fd < 0) return why;
  if (std::uintmax_t(st.st_size) != want.bytes) {  // size first: a truncated file costs no read
    ::close(fd);
    return std::to_string(st.st_size) + " bytes, recorded " + std::to_string(want.bytes);
  }
  return hash_fd(fd) == want.xxh3 ? "" : "its content hash differs from the recorded one";
}

FileDigest digest_file(const fs::path& path) {
  struct stat st {};
  std::string why;
  const int fd = open_regular(path, st, why);
  const std::string hash = fd < 0 ? std::string() : hash_fd(fd);
  if (hash.empty())
    throw RuntimeFailure(path.string() + ": cannot hash the written file: " + (fd < 0 ? why : "read error"));
  return {std::uintmax_t(st.st_size), hash};
}

std::size_t remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> stale;  // collected first: removing while iterating is unspecified
  fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
  for (const fs::recursive_directory_iterator end; !ec && it != end; it.increment(ec)) {
    const pid_t pid = temporary_pid(it->path().filename().string());
    // kill(pid, 0) fails with ESRCH only when no such process exists; EPERM means it lives.
    if (pid > 0 && it->symlink_status(ec).type() == fs::file_type::regular && ::kill(pid, 0) != 0 && errno == ESRCH)
      stale.push_back(it->path());
  }
  std::size_t removed = 0;
  for (const fs::path& p : stale) removed += fs::remove(p, ec);
  return removed;
}

}  // namespace duo::suite
