#pragma once
// Text outputs (JSON reports) are written under a temporary name in the same
// directory and renamed into place, so readers never see a half-written file.
#include <filesystem>
#include <string_view>

namespace duo {

// The hidden temporary beside `path` that an output is written to before the
// rename: .<name>.tmp<pid>, in the same directory so the rename is atomic.
std::filesystem::path temporary_path_for(const std::filesystem::path& path);

// Throws RuntimeFailure naming the path when the write or the rename fails.
void write_text_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace duo
