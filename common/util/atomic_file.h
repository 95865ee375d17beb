#pragma once
// Outputs (images, JSON, HTML, PNG heat maps) are written whole or not at all.
// A regular file (or a new one) is written under a temporary name in the same
// directory, every write checked, fsync'ed, and renamed into place, so readers
// never see a half-written file and a full disk never replaces a good file.
// A target that exists and is not a regular file (a FIFO, /dev/stdout, a
// character device) is written directly and never renamed over: it is the
// user's, not ours to replace.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string_view>
#include <vector>

namespace duo {

// The hidden temporary beside `path` that an output is written to before the
// rename: .<name>.tmp<pid>, in the same directory so the rename is atomic.
std::filesystem::path temporary_path_for(const std::filesystem::path& path);

// Whether `entry` is such a temporary left by a writer that no longer exists
// (a killed run's: SIGKILL runs no cleanup): a regular file, not a link, named
// exactly .<name>.tmp<pid>, with no process `pid` here. When `of` is given, it
// must also be a temporary of the output named `of` (a file name).
bool is_stale_temporary(const std::filesystem::directory_entry& entry, std::string_view of = {});

// Checks an output path before the work that fills it, so a bad path costs
// nothing: refuses (InputError) a directory, a path that names one of the
// command's `inputs` (the same file by device and inode, or by path), and
// creates missing parent folders (InputError naming the path when it cannot).
void prepare_output(const std::filesystem::path& path, std::span<const std::filesystem::path> inputs = {});

// Where write_file_atomically's writer puts its bytes, at any offset (encoders
// seek back to fill in tables): the temporary of a regular target, or memory
// for a FIFO or device, written out in order once the writer is done. The
// first failure is kept, so no short write can pass unnoticed, whatever the
// writer does with the result.
class CheckedFile {
 public:
  // False (and the failure kept) when the bytes could not all be written.
  bool pwrite(const void* data, std::size_t size, std::uint64_t offset);
  std::uint64_t size() const { return size_; }
  bool failed() const { return error_ != 0; }  // reported, with errno's reason, after the writer

 private:
  friend void write_file_atomically(const std::filesystem::path&, const std::function<void(CheckedFile&)>&);
  int fd_ = -1;                 // the temporary; -1: into memory_
  std::vector<char> memory_;    // a FIFO's or device's bytes, in order
  std::uint64_t size_ = 0;      // the end of what was written
  int error_ = 0;               // errno of the first failure, 0 if none
};

// Writes `path` as above with `writer`. Throws RuntimeFailure naming the path
// and the system's reason when any write, sync, close or rename fails; nothing
// is left behind. Also removes this name's temporaries left by killed runs
// (their process is gone).
void write_file_atomically(const std::filesystem::path& path, const std::function<void(CheckedFile&)>& writer);

// write_file_atomically of `bytes`.
void write_text_atomically(const std::filesystem::path& path, std::string_view bytes);
void write_bytes_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

}  // namespace duo
