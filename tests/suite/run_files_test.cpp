// The checks on paths and ids that a run directory's files name (suite/run_files.h).
#include "suite/run_files.h"

#include <sys/stat.h>

#include <fstream>

#include <gtest/gtest.h>

#include "common/util/error.h"
#include "tests/support/temp_dir.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;

TEST(RunFiles, PathsAreRelativeWithoutDotComponents) {
  EXPECT_EQ(relative_run_path("images/a.png", "r"), fs::path("images/a.png"));
  for (const char* bad : {"", "/etc/passwd", "../x", "images/../../x", "a//b", "./a", "a/.", "a/"})
    EXPECT_THROW(relative_run_path(bad, "r"), InputError) << bad;
}

TEST(RunFiles, JobIdsAreLettersDigitsAndDashUnderscoreDot) {
  EXPECT_NO_THROW(check_job_id("0123abcdef-x_y.z", "m"));
  for (const char* bad : {"", ".x", "../x", "a/b", "a b", "a\\b", "a\n"})
    EXPECT_THROW(check_job_id(bad, "m"), InputError) << bad;
}

class RunFilesOnDisk : public test::TempDirTest {};

// A link out of the directory is refused; FIFOs are refused without blocking; sizes are bounded.
TEST_F(RunFilesOnDisk, ReadsStayInsideAndTakeOnlyBoundedRegularFiles) {
  fs::create_directories(dir / "run");
  fs::create_directory_symlink(dir, dir / "run" / "out");
  EXPECT_THROW(inside(dir / "run", "out/x.png", "r"), InputError);
  EXPECT_EQ(inside(dir / "run", "images/x.png", "r"), fs::weakly_canonical(dir / "run" / "images" / "x.png"));

  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0644), 0);
  EXPECT_THROW(read_bounded(dir / "fifo", 100, "r"), InputError);
  EXPECT_EQ(digest_mismatch(dir / "fifo", {}), "not a regular file");
  EXPECT_EQ(read_bounded(dir / "none", 100, "r"), std::nullopt);
  std::ofstream(dir / "ten") << "0123456789";
  EXPECT_EQ(read_bounded(dir / "ten", 10, "r"), "0123456789");
  EXPECT_THROW(read_bounded(dir / "ten", 9, "r"), InputError);

  const FileDigest d = digest_file(dir / "ten");
  EXPECT_EQ(d, digest_bytes("0123456789"));
  EXPECT_EQ(digest_mismatch(dir / "ten", d), "");
  std::ofstream(dir / "ten") << "0123456788";
  EXPECT_EQ(digest_mismatch(dir / "ten", d), "its content hash differs from the recorded one");
  std::ofstream(dir / "ten") << "";
  EXPECT_EQ(digest_mismatch(dir / "ten", d), "0 bytes, recorded 10");
}

}  // namespace
}  // namespace duo::suite
