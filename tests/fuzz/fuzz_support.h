#pragma once
// What the fuzz targets share: a scratch directory of the process's own, into
// which each input is written under the file name its loader expects, because
// the loaders read files (by extension) rather than bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace duo::fuzz {

// Per process (libFuzzer's -fork and -jobs run several), removed at exit (a
// crash leaves it: scripts/fuzz gives all of a run's processes one parent
// directory, $DUO_FUZZ_SCRATCH, and removes that). Otherwise in /dev/shm where
// there is one: writing each input to a disk-backed /tmp cost 2.4 ms, ten
// times the loaders' own work.
class ScratchDir {
 public:
  ScratchDir() : path_(base() / ("duo_fuzz_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  static std::filesystem::path base() {
    if (const char* dir = std::getenv("DUO_FUZZ_SCRATCH"); dir && *dir) return dir;
    std::error_code ec;
    return std::filesystem::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0
               ? std::filesystem::path("/dev/shm")
               : std::filesystem::temp_directory_path();
  }

  std::filesystem::path path_;
};

inline const std::filesystem::path& scratch_dir() {
  static const ScratchDir dir;
  return dir.path();
}

// Writes the input as scratch_dir()/name and returns that path.
inline std::filesystem::path write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path path = scratch_dir() / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

}  // namespace duo::fuzz
