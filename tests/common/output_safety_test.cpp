// Outputs are never half-written or poisoned: NaN and inf never reach a file
// (common/image/image_io.h), and an interrupted write leaves no temporary
// behind (common/util/interrupt_cleanup.h).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "common/image/image_io.h"
#include "common/util/atomic_file.h"
#include "common/util/setting_spec.h"
#include "common/util/settings.h"
#include "common/util/text_file.h"
#include "common/util/interrupt_cleanup.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

namespace fs = std::filesystem;

class OutputSafety : public test::TempDirTest {};

TEST_F(OutputSafety, NonFiniteValuesAreWrittenAsZeroAndCounted) {
  Image image(4, 2, {"R", "G", "B", "depth"});
  for (float& v : image.data()) v = 0.5f;
  image.at(1, 0, 0) = std::numeric_limits<float>::quiet_NaN();
  image.at(2, 1, 3) = std::numeric_limits<float>::infinity();
  image.at(3, 1, 1) = -std::numeric_limits<float>::infinity();
  ASSERT_EQ(count_nonfinite(image), 3u);
  write_image(image, dir / "out.exr");
  write_image(image, dir / "out.png");
  const Image back = read_image(dir / "out.exr");
  EXPECT_EQ(count_nonfinite(back), 0u);
  EXPECT_EQ(back.metadata.at("nonfinite_values"), "3");
  EXPECT_EQ(back.at(1, 0, 0), 0.0f);
  EXPECT_EQ(back.at(0, 0, 0), 0.5f);  // the finite values are untouched
  EXPECT_EQ(count_nonfinite(read_image(dir / "out.png")), 0u);
  // A clean image carries no count.
  Image clean(2, 2, {"R", "G", "B"});
  write_image(clean, dir / "clean.exr");
  EXPECT_EQ(read_image(dir / "clean.exr").metadata.count("nonfinite_values"), 0u);
}

// A child process registers a temporary and is sent SIGTERM: it dies of the
// signal (the handler re-raises it) and the registered file is gone, while a
// file nobody registered stays.
TEST_F(OutputSafety, InterruptRemovesPendingTemporariesAndStillEndsTheProcess) {
  const fs::path pending = dir / ".out.exr.tmp1", bystander = dir / "keep.txt";
  std::ofstream(bystander) << "x";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    install_interrupt_cleanup();
    std::ofstream(pending) << "half";
    const PendingOutput guard(pending);
    ::raise(SIGTERM);
    ::_exit(0);  // not reached: the handler ends the process with the signal
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "status " << status;
  EXPECT_FALSE(fs::exists(pending));
  EXPECT_TRUE(fs::exists(bystander));
}

// SIGKILL runs no cleanup: the next write of the same name removes the
// temporaries whose process is gone, and nothing else.
TEST_F(OutputSafety, StaleTemporariesOfKilledRunsAreRemoved) {
  const fs::path target = dir / "a.json";
  const fs::path dead = dir / ".a.json.tmp999999999", live = dir / (".a.json.tmp" + std::to_string(::getppid()));
  const fs::path other = dir / ".b.json.tmp999999999", unrelated = dir / ".a.json.tmpx";
  for (const fs::path& p : {dead, live, other, unrelated}) std::ofstream(p) << "partial";
  write_text_atomically(target, "{}\n");
  EXPECT_EQ(read_text(target), "{}\n");
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));       // its writer may still be running
  EXPECT_TRUE(fs::exists(other));      // another output's: cleaned when that one is written
  EXPECT_TRUE(fs::exists(unrelated));  // not our pattern
}

// Integer settings take whole numbers only (nlohmann turned 1.5 into 1), within
// their type; a range read names its bounds; an unknown key gets the nearest
// name that a technique asked for.
TEST(SettingsReads, IntegersAreWholeAndInRangeAndTyposGetTheNearestName) {
  Settings s;
  s.set("spp", 1.5);
  EXPECT_THROW(s.get<int>("spp", 1), InputError);
  s.set("spp", 4.0);
  EXPECT_EQ(s.get<int>("spp", 1), 4);
  s.set("spp", 1e30);
  EXPECT_THROW(s.get<int>("spp", 1), InputError);
  s.set("spp", 0);
  try {
    read_setting(s, {.key = "spp", .type = SettingSpec::Type::Integer, .fallback = 16, .lo = 1, .hi = 1 << 20});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--set spp=0: must be from 1 to 1048576");
  }
  Settings t;
  t.set("shadow.filtr", "pcf");
  t.get<std::string>("shadow.filter", "hard");
  try {
    t.require_all_used();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--set: unknown setting(s): shadow.filtr (did you mean 'shadow.filter'?)");
  }
}

}  // namespace
}  // namespace duo
