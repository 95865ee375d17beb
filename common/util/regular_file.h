#pragma once
// Reading a file we do not trust (one a scene names, one a run directory
// names). Only a regular file is read: a FIFO blocks the reader until someone
// writes to it, a device may never end, a directory has no bytes. The path is
// stat'ed first, so a FIFO or a device is never opened, then opened
// non-blocking and checked again on the descriptor, so a swap in between is
// refused too. The size the descriptor gave is what a caller checks against
// its cap before a byte is read.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace duo {

// One regular file open for reading; the descriptor is closed with it.
class RegularFile {
 public:
  enum class Status { open, missing, not_regular, failed };

  explicit RegularFile(const std::filesystem::path& path);
  ~RegularFile();
  RegularFile(const RegularFile&) = delete;
  RegularFile& operator=(const RegularFile&) = delete;

  Status status() const;
  // Why it is not open: "no such file", "a FIFO, not a regular file" ("a
  // directory", "a character device", …), or the system's reason; "" when open.
  std::string why() const;
  // Bytes, as the open descriptor's fstat gave them; 0 when not open.
  std::uint64_t size() const { return size_; }

  // Reads on to the end or to `limit` bytes, whichever comes first, in blocks
  // of at most 1 MiB: `take` gets each block as it arrives and may throw to
  // stop the read there. False, with errno set, on a read error.
  bool read_blocks(const std::function<void(std::span<const unsigned char>)>& take,
                   std::uint64_t limit = std::numeric_limits<std::uint64_t>::max());

 private:
  int fd_ = -1;
  int error_ = 0;  // errno of the stat, open or fstat that failed
  unsigned mode_ = 0;  // st_mode, for why()
  std::uint64_t size_ = 0;
};

// The whole of `path`, never past the size the open saw (a file that grows
// while it is read is not followed). `admit` sees that size before a byte is
// read and may throw to refuse it (the memory cap); `on_read` sees the bytes
// read so far after each block and may throw to stop the read there (the OBJ
// loader counts triangles as the file arrives). Throws InputError "<path>:
// <why()>" when it is no regular file, "<path>: <the system's reason>" when a
// read fails.
std::vector<unsigned char> read_regular_file(const std::filesystem::path& path,
                                             const std::function<void(std::uint64_t)>& admit = {},
                                             const std::function<void(std::span<const unsigned char>)>& on_read = {});

}  // namespace duo
