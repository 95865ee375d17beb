#include "bench/tutorial_pathtracer.h"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/util/error.h"

namespace duo::bench {
namespace {

std::string triple(glm::vec3 v) {
  std::ostringstream s;
  s << v.x << " " << v.y << " " << v.z;
  return s.str();
}

void write_obj(const Scene& scene, const std::filesystem::path& obj, const std::filesystem::path& mtl) {
  std::ofstream m(mtl), o(obj);
  for (const Material& mat : scene.materials) {
    m << "newmtl " << mat.name << "\n";
    m << "Kd " << triple(mat.type == MaterialType::Mirror ? mat.reflectance : mat.albedo) << "\n";
    if (mat.type == MaterialType::Emissive) m << "Ke " << triple(mat.radiance) << "\n";
  }
  o << "mtllib " << mtl.filename().string() << "\n";
  std::size_t base = 1;
  for (const TriangleMesh& mesh : scene.meshes) {
    o << "o " << mesh.name << "\nusemtl " << scene.materials.at(mesh.material).name << "\n";
    for (glm::vec3 p : mesh.positions) o << "v " << triple(p) << "\n";
    for (glm::vec3 n : mesh.normals) o << "vn " << triple(n) << "\n";
    for (glm::uvec3 t : mesh.triangles)
      o << "f " << base + t.x << "//" << base + t.x << " " << base + t.y << "//" << base + t.y << " " << base + t.z
        << "//" << base + t.z << "\n";
    base += mesh.positions.size();
  }
  if (!o || !m) throw RuntimeFailure(obj.string() + ": cannot write the bench OBJ");
}

}  // namespace

std::optional<ProcessTiming> time_embree_tutorial(const Scene& scene, int spp, int max_path_length, int threads,
                                                  const std::filesystem::path& dir) {
  if (std::system("command -v pathtracer >/dev/null 2>&1") != 0) return std::nullopt;
  std::filesystem::create_directories(dir);
  const auto obj = dir / "bench.obj", mtl = dir / "bench.mtl", out = dir / "tutorial.ppm";
  write_obj(scene, obj, mtl);
  const Camera& c = scene.camera;
  std::ostringstream cmd;
  cmd << "pathtracer -i " << obj << " --vp " << triple(c.position) << " --vi " << triple(c.look_at) << " --vu "
      << triple(c.up) << " --fov " << c.vfov_deg << " --size " << c.width << " " << c.height << " --spp " << spp
      << " --max-path-length " << max_path_length << " --threads " << threads;
  for (const Light& l : scene.lights) {
    if (l.type == LightType::Point || l.type == LightType::Spot)
      cmd << " --pointlight " << triple(l.position) << " " << triple(l.intensity);
    else if (l.type == LightType::Directional)
      cmd << " --directionallight " << triple(l.direction) << " " << triple(l.irradiance);
  }
  cmd << " -o " << out << " >/dev/null 2>&1";
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(cmd.str().c_str());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (status != 0) throw RuntimeFailure("bench: Embree's tutorial path tracer failed: " + cmd.str());
  return ProcessTiming{cmd.str(), seconds};
}

}  // namespace duo::bench
