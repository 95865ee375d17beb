#pragma once
// The files that a run directory's own files (records, the manifest) name. A
// run directory may come from elsewhere (a cluster, a colleague, a full disk),
// so nothing it says is trusted: a path it names is relative, has no empty,
// "." or ".." component, and resolves (links followed) inside the directory;
// a file read through it must be a regular file (a FIFO would hang the
// reader) of bounded size; a job id, which names files, is letters, digits,
// '-', '_' and '.', not starting with '.'. Each output a job writes is
// recorded with its size and content hash, so a reader can tell it is whole.
// Refusals are InputError naming `where` (the file and the record or field).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace duo::suite {

// The largest file a run directory may name (an image or an EXR), bytes.
inline constexpr std::uintmax_t kMaxRunFileBytes = std::uintmax_t(1) << 30;

struct FileDigest {
  std::uintmax_t bytes = 0;
  std::string xxh3;  // 128-bit XXH3 of the bytes (suite/content_hash.h), 32 hex digits
  bool operator==(const FileDigest&) const = default;
};

FileDigest digest_bytes(std::string_view bytes);

void check_job_id(const std::string& id, const std::string& where);

// `text` as a path relative to a run directory, checked as above (not yet against a directory).
std::filesystem::path relative_run_path(const std::string& text, const std::string& where);

// root/relative with links resolved, after checking it stays inside root.
std::filesystem::path inside(const std::filesystem::path& root, const std::filesystem::path& relative,
                             const std::string& where);

// The bytes of `path`; nullopt when nothing is there. InputError when it is not
// a regular file or is larger than `max_bytes`. Never blocks on a FIFO.
std::optional<std::string> read_bounded(const std::filesystem::path& path, std::uintmax_t max_bytes,
                                        const std::string& where);

// Why `path` is not the file `want` describes, or "" when it is: compared by
// size first, then (streamed, never held whole) by hash. A FIFO, a directory
// or a device is never opened for reading.
std::string digest_mismatch(const std::filesystem::path& path, const FileDigest& want);

// The digest of the regular file at `path`; RuntimeFailure when it is not one.
FileDigest digest_file(const std::filesystem::path& path);

// Removes, anywhere under `dir`, the hidden temporaries .<name>.tmp<pid>
// (common/util/atomic_file.h) whose writer is no longer a process here (a
// killed run's): only regular files of exactly that pattern. Returns how many.
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace duo::suite
