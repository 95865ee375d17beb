#pragma once
// Outputs (images, JSON, HTML, PNG heat maps) are written whole or not at all.
// A regular file (or a new one) is written under a temporary name in the same
// directory, every write checked, fsync'ed, and renamed into place, so readers
// never see a half-written file and a full disk never replaces a good file.
// A target that exists and is not a regular file (a FIFO, /dev/stdout, a
// character device) is written directly and never renamed over: it is the
// user's, not ours to replace.
#include <filesystem>
#include <span>
#include <string_view>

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

// Writes `bytes` to `path` as above. Throws RuntimeFailure naming the path and
// the system's reason when any write, flush, close or rename fails; nothing
// is left behind. Also removes this name's temporaries left by killed runs
// (their process is gone).
void write_text_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace duo
