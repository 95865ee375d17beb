#pragma once
// The whole of a text file: logs, scripts and results read back.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace duo {

// The file's bytes; empty when it does not exist or cannot be read.
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace duo
