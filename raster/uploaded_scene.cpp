#include "raster/uploaded_scene.h"

#include <algorithm>
#include <cstring>

namespace duo::raster {
namespace {

bool same_mesh(const TriangleMesh& a, const TriangleMesh& b) {
  return a.object_id == b.object_id && a.material == b.material && a.positions == b.positions &&
         a.normals == b.normals && a.triangles == b.triangles && a.uvs == b.uvs && a.tangents == b.tangents;
}

bool has_maps(const Scene& scene) {
  return std::any_of(scene.materials.begin(), scene.materials.end(), [](const Material& m) { return m.textured(); });
}

}  // namespace

bool UploadedScene::matches(const Scene& scene, float anisotropy) const {
  if (!gpu_ || anisotropy != anisotropy_ || scene.meshes.size() != meshes_.size() ||
      scene.materials.size() != materials_.size())
    return false;
  for (std::size_t i = 0; i < meshes_.size(); ++i)
    if (!same_mesh(scene.meshes[i], meshes_[i])) return false;
  const std::vector<GpuMaterial> materials = gpu_materials(scene);
  return std::memcmp(materials.data(), materials_.data(), materials.size() * sizeof(GpuMaterial)) == 0;
}

const GpuScene& UploadedScene::get(const Scene& scene, float anisotropy, bool& reused) {
  reused = !has_maps(scene) && matches(scene, anisotropy);
  if (reused) return *gpu_;
  gpu_.reset();  // the old buffers go before the new ones are made
  meshes_.clear();
  materials_.clear();
  gpu_ = std::make_unique<GpuScene>(scene, anisotropy);
  std::size_t vertices = 0;
  for (const TriangleMesh& m : scene.meshes) vertices += m.positions.size();
  anisotropy_ = -1.0f;  // not kept: matches nothing
  if (!has_maps(scene) && vertices <= kMaxKeptVertices) {
    meshes_ = scene.meshes;
    materials_ = gpu_materials(scene);
    anisotropy_ = anisotropy;
  }
  return *gpu_;
}

}  // namespace duo::raster
