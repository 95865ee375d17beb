// frame_ms: the raster frame the point-light target is judged by sums the per-frame
// passes and leaves out the CPU setup steps and the readback.
#include "bench/raster_passes.h"

#include <gtest/gtest.h>

namespace duo::bench {
namespace {

TEST(FrameMs, LeavesOutSetupStepsAndReadback) {
  const std::vector<PassTime> passes{{"gbuffer", 1.0},       {"shadow.ceiling", 2.0}, {"ao_setup", 100.0},
                                     {"ssao", 4.0},          {"lighting_setup", 200.0}, {"lighting", 8.0},
                                     {"readback", 400.0},    {"moments_setup", 800.0}};
  EXPECT_DOUBLE_EQ(frame_ms(passes), 15.0);
}

TEST(FrameMs, CountsALightWhoseNameEndsInSetup) {
  // A light called "lamp_setup" has a shadow pass like any other light's.
  EXPECT_DOUBLE_EQ(frame_ms({{"shadow.lamp_setup", 3.0}, {"reflection_capture.x_setup", 5.0}}), 8.0);
}

TEST(FrameMs, NoPassesCostNothing) { EXPECT_DOUBLE_EQ(frame_ms({}), 0.0); }

}  // namespace
}  // namespace duo::bench
