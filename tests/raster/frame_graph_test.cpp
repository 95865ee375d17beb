// The frame graph (raster/frame_graph.h): passes kept by what the frame's
// outputs need, in the order they were added; and the rasterizer's frame
// built on it, which runs the reflection pass only for a scene with a mirror.
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "raster/frame_graph.h"
#include "raster/frame_passes.h"
#include "tests/support/scene_builders.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

using Names = std::vector<std::string>;

FrameGraph::Pass pass(const std::string& name, Names reads, Names writes, Names* log) {
  return {name, std::move(reads), std::move(writes), [name, log] { log->push_back(name); }};
}

TEST(FrameGraph, KeepsWhatTheOutputsNeedInOrder) {
  Names log;
  FrameGraph g;
  g.add(pass("gbuffer", {"scene"}, {"gbuffer"}, &log));
  g.add(pass("shadow", {"scene"}, {"shadows"}, &log));
  g.add(pass("unread", {"gbuffer"}, {"probe"}, &log));  // nothing reads the probe
  g.add(pass("lighting", {"gbuffer", "shadows"}, {"lighting"}, &log));
  g.add(pass("debug view", {"lighting"}, {"debug"}, &log));
  g.add(pass("readback", {"lighting"}, {"image"}, &log));
  EXPECT_EQ(g.plan({"image"}), (Names{"gbuffer", "shadow", "lighting", "readback"}));
  EXPECT_EQ(g.plan({"debug"}), (Names{"gbuffer", "shadow", "lighting", "debug view"}));
  EXPECT_EQ(g.plan({"probe"}), (Names{"gbuffer", "unread"}));
  EXPECT_TRUE(g.plan({"nothing"}).empty());
  EXPECT_EQ(g.execute({"image"}), (Names{"gbuffer", "shadow", "lighting", "readback"}));
  EXPECT_EQ(log, (Names{"gbuffer", "shadow", "lighting", "readback"}));  // run once each, in order
}

TEST(FrameGraph, EveryWriterOfANeededResourceRuns) {
  Names log;
  FrameGraph g;
  g.add(pass("shadow.sun", {}, {"shadows"}, &log));
  g.add(pass("shadow.lamp", {}, {"shadows"}, &log));
  g.add(pass("lighting", {"shadows"}, {"image"}, &log));
  EXPECT_EQ(g.plan({"image"}), (Names{"shadow.sun", "shadow.lamp", "lighting"}));
}

TEST(FrameGraph, AReadBeforeItsWriteIsRefused) {
  Names log;
  FrameGraph g;
  g.add(pass("lighting", {"shadows"}, {"image"}, &log));
  g.add(pass("shadow", {}, {"shadows"}, &log));
  EXPECT_THROW(g.plan({"image"}), std::logic_error);
  EXPECT_THROW(g.execute({"image"}), std::logic_error);
  EXPECT_TRUE(log.empty()) << "nothing runs in a frame that cannot be ordered";
}

// The rasterizer's own frame: a scene without a mirror culls the reflection
// pass (its technique still adds it), one with a mirror keeps it; AO and
// resolve are added only when they are asked for.
TEST(FrameGraph, TheFrameCullsTheReflectionPassWithoutAMirror) {
  RenderDevice& device = RenderDevice::get();
  auto plan = [&](const Scene& scene, const test::SettingList& list) {
    Settings settings;
    for (const auto& [k, v] : list) settings.set(k, v);
    const ShadowOptions shadow = ShadowOptions::read(settings);
    const SupersamplingOptions supersampling = SupersamplingOptions::read(settings);
    const AoOptions ao = AoOptions::read(settings);
    const ReflectionOptions reflection = ReflectionOptions::read(settings);
    const IblOptions ibl = IblOptions::read(settings);
    const CameraDepth depth = CameraDepth::read(settings);
    const RenderDevice::Session session(device);
    const GpuScene gpu(scene);
    gl::PassTimer timer;
    Frame f{.scene = scene, .gpu_scene = gpu, .bounds = scene.bounds(), .shadow_options = shadow,
            .supersampling = supersampling, .ao_options = ao, .reflection_options = reflection, .ibl_options = ibl,
            .camera_depth = depth,
            .world_origin = {}, .aa = supersampling.block(), .device = device, .errors = device.errors(), .timer = timer};
    FrameGraph graph;
    add_frame_passes(graph, f);
    return graph.plan({"image"});
  };
  const Scene plain = test::box_over_plane(test::directional("sun", {1.0f, -1.0f, 0.2f}, glm::vec3(3.0f)), 32);
  EXPECT_EQ(plan(plain, {}), (Names{"gbuffer", "shadows", "lighting", "readback"}));
  EXPECT_EQ(plan(plain, {{"ao.technique", "ssao"}, {"aa", 2}}),
            (Names{"gbuffer", "shadows", "ambient_occlusion", "lighting", "resolve", "readback"}));
  Scene mirrored = plain;
  mirrored.materials.front().type = MaterialType::Mirror;
  EXPECT_EQ(plan(mirrored, {}), (Names{"gbuffer", "shadows", "reflection", "lighting", "readback"}));
  Scene metal = plain;  // the environment's image-based lighting runs for metallic-roughness frames only
  metal.materials.front().type = MaterialType::MetallicRoughness;
  EXPECT_EQ(plan(metal, {}), (Names{"gbuffer", "shadows", "ibl", "lighting", "readback"}));
}

}  // namespace
}  // namespace duo::raster
