#include "suite/run_files.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <span>
#include <vector>

#include "common/util/atomic_file.h"
#include "common/util/error.h"
#include "common/util/regular_file.h"
#include "suite/content_hash.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;

// Why `file` was not opened, in a run's words: "missing", "not a regular file" or the system's reason.
std::string refusal(const RegularFile& file) {
  switch (file.status()) {
    case RegularFile::Status::missing: return "missing";
    case RegularFile::Status::not_regular: return "not a regular file";
    default: return file.why();
  }
}

// The XXH3 of an open file, streamed; empty on a read error.
std::string hash_of(RegularFile& file) {
  ContentHash h;
  const bool ok = file.read_blocks([&](std::span<const unsigned char> block) { h.bytes(block.data(), block.size()); });
  return ok ? h.hex() : std::string();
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
  fs::path full = ec ? fs::path() : fs::weakly_canonical(base / relative, ec);
  if (ec) throw InputError(where + ": " + relative.string() + ": " + ec.message());
  if (std::mismatch(base.begin(), base.end(), full.begin(), full.end()).first != base.end())
    throw InputError(where + ": " + relative.string() + " leads outside " + root.string() + " (through a link)");
  return full;
}

std::optional<std::string> read_bounded(const fs::path& path, std::uintmax_t max_bytes, const std::string& where) {
  RegularFile file(path);
  if (file.status() == RegularFile::Status::missing) return std::nullopt;
  if (file.status() != RegularFile::Status::open) throw InputError(where + ": " + path.string() + ": " + refusal(file));
  if (file.size() > max_bytes)
    throw InputError(where + ": " + path.string() + ": " + std::to_string(file.size()) + " bytes, more than the " +
                     std::to_string(max_bytes) + " allowed");
  std::string bytes;
  bytes.reserve(file.size());
  const bool ok = file.read_blocks(
      [&](std::span<const unsigned char> block) { bytes.append(reinterpret_cast<const char*>(block.data()), block.size()); },
      max_bytes);
  if (!ok) throw InputError(where + ": " + path.string() + ": cannot read: " + std::strerror(errno));
  return bytes;
}

std::string digest_mismatch(const fs::path& path, const FileDigest& want) {
  RegularFile file(path);
  if (file.status() != RegularFile::Status::open) return refusal(file);
  if (file.size() != want.bytes)  // size first: a truncated file costs no read
    return std::to_string(file.size()) + " bytes, recorded " + std::to_string(want.bytes);
  return hash_of(file) == want.xxh3 ? "" : "its content hash differs from the recorded one";
}

FileDigest digest_file(const fs::path& path) {
  RegularFile file(path);
  const bool open = file.status() == RegularFile::Status::open;
  const std::string hash = open ? hash_of(file) : std::string();
  if (hash.empty())
    throw RuntimeFailure(path.string() + ": cannot hash the written file: " + (open ? "read error" : refusal(file)));
  return {file.size(), hash};
}

std::size_t remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> stale;  // collected first: removing while iterating is unspecified
  fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
  for (const fs::recursive_directory_iterator end; !ec && it != end; it.increment(ec))
    if (is_stale_temporary(*it)) stale.push_back(it->path());
  std::size_t removed = 0;
  for (const fs::path& p : stale) removed += fs::remove(p, ec);
  return removed;
}

}  // namespace duo::suite
