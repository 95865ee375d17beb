#pragma once
// The last scene uploaded to the GPU, kept on the render device for the next
// frame: a frame whose meshes and materials are the last one's (a light or the
// camera moved: duorender serve, the Python module, an animation's frames)
// draws the buffers already there instead of uploading them again. The test
// is exact, field by field against a copy of what the buffers hold. A scene
// with texture maps (whose images are not compared), or past
// kMaxKeptVertices (whose copy would cost as much memory as its buffers), is
// uploaded afresh every frame.
#include <cstddef>
#include <memory>
#include <vector>

#include "common/scene/scene.h"
#include "raster/scene_gpu.h"

namespace duo::raster {

class UploadedScene {
 public:
  static constexpr std::size_t kMaxKeptVertices = 1u << 20;

  // The scene's GPU buffers; `reused` says whether the last upload served.
  // Needs the device's context current (a RenderDevice::Session).
  const GpuScene& get(const Scene& scene, float anisotropy, bool& reused);

 private:
  bool matches(const Scene& scene, float anisotropy) const;

  std::vector<TriangleMesh> meshes_;  // the kept copy: what the buffers hold
  std::vector<GpuMaterial> materials_;
  float anisotropy_ = 0.0f;
  std::unique_ptr<GpuScene> gpu_;
};

}  // namespace duo::raster
