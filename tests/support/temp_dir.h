#pragma once
// A fixture giving each test a fresh, empty directory of its own, removed after
// the test: per process and test name, so parallel ctest runs never share one.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

namespace duo::test {

class TempDirTest : public ::testing::Test {
 protected:
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("duo_test_" + std::to_string(::getpid()) + "_" +
                               ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
};

}  // namespace duo::test
