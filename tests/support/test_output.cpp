#include "tests/support/test_output.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <optional>

#include <gtest/gtest.h>

#include "common/image/image_io.h"

namespace duo::test {
namespace {

std::optional<std::filesystem::path> requested_folder() {
  const char* dir = std::getenv("DUO_TEST_OUTPUT");
  if (dir == nullptr || *dir == '\0') return std::nullopt;
  return std::filesystem::path(dir);
}

}  // namespace

void maybe_write(const Image& image, const std::string& name) {
  if (const auto folder = requested_folder()) write_image(image, *folder / (name + ".exr"));
}

void save_if_failed(const Image& image, const std::string& name) {
  if (!::testing::Test::HasFailure()) return;
  const std::filesystem::path path =
      requested_folder().value_or(std::filesystem::path(::testing::TempDir())) / (name + ".exr");
  try {
    write_image(image, path);
    std::printf("[failure image] %s\n", path.string().c_str());
  } catch (const std::exception& e) {
    std::printf("[failure image] could not write %s: %s\n", path.string().c_str(), e.what());
  }
}

}  // namespace duo::test
