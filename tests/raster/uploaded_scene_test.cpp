// The upload kept between frames (raster/uploaded_scene.h): a frame whose
// meshes and materials are the last one's reuses the GPU buffers and renders
// exactly what a fresh upload renders; any change to them, or texture maps,
// uploads afresh.
#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "tests/raster/test_scenes.h"

namespace duo::raster {
namespace {

Scene acne(float elevation_deg) {
  return load_scene(std::filesystem::path(DUO_SCENES_DIR) / "acne-grazing.json",
                    {{"camera.width", "96"}, {"camera.height", "64"},
                     {"lights.sun.elevation_deg", std::to_string(elevation_deg)}});
}

std::string upload(const RenderResult& r) { return r.image.metadata.at("raster.upload"); }

TEST(UploadedScene, AMovedLightReusesTheBuffersAndRendersAsAFreshUpload) {
  test::render_raster(acne(5.0f));
  const RenderResult reused = test::render_raster(acne(3.0f));
  EXPECT_EQ(upload(reused), "reused");
  Scene other = acne(3.0f);
  other.meshes.back().positions[0].y += 0.25f;  // a moved vertex: another upload
  EXPECT_EQ(upload(test::render_raster(other)), "uploaded");
  const RenderResult fresh = test::render_raster(acne(3.0f));
  EXPECT_EQ(upload(fresh), "uploaded");
  ASSERT_EQ(fresh.image.data().size(), reused.image.data().size());
  EXPECT_TRUE(std::equal(fresh.image.data().begin(), fresh.image.data().end(), reused.image.data().begin()))
      << "reused buffers render bit for bit what a fresh upload renders";
  Scene recoloured = acne(3.0f);
  recoloured.materials.front().albedo *= 0.5f;
  EXPECT_EQ(upload(test::render_raster(recoloured)), "uploaded") << "a material changed";
}

TEST(UploadedScene, ATexturedSceneIsUploadedEveryFrame) {
  const Scene textured = load_scene(std::filesystem::path(DUO_SCENES_DIR) / "textured-ground.json",
                                    {{"camera.width", "48"}, {"camera.height", "32"}});
  test::render_raster(textured);
  EXPECT_EQ(upload(test::render_raster(textured)), "uploaded") << "its images are not compared";
}

}  // namespace
}  // namespace duo::raster
