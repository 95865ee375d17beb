#include "suite/scene_hash.h"

#include "suite/content_hash.h"

namespace duo::suite {

std::string scene_hash(const Scene& scene) {
  ContentHash h;
  h.text("duorender scene 1");
  const Camera& c = scene.camera;
  h.vec(c.position).vec(c.look_at).vec(c.up).number(c.vfov_deg).integer(c.width).integer(c.height);
  h.integer(std::int64_t(scene.lights.size()));
  for (const Light& l : scene.lights) {
    h.text(l.name).integer(int(l.type)).vec(l.position).vec(l.direction).vec(l.irradiance).vec(l.intensity);
    h.number(l.inner_deg).number(l.outer_deg).number(l.radius).number(l.angular_radius_deg);
    for (glm::vec3 corner : l.corners) h.vec(corner);
    h.vec(l.radiance).integer(l.two_sided);
  }
  h.integer(std::int64_t(scene.materials.size()));
  for (const Material& m : scene.materials)
    h.text(m.name).integer(int(m.type)).vec(m.albedo).vec(m.reflectance).vec(m.radiance).vec(m.specular).number(m.exponent);
  h.integer(std::int64_t(scene.meshes.size()));
  for (const TriangleMesh& m : scene.meshes) {
    h.text(m.name).integer(m.object_id).integer(m.material).integer(m.area_light);
    h.floats({&m.positions.data()->x, 3 * m.positions.size()});
    h.floats({&m.normals.data()->x, 3 * m.normals.size()});
    h.integer(std::int64_t(m.triangles.size()));
    h.bytes(m.triangles.data(), m.triangles.size() * sizeof(glm::uvec3));  // packed uint32 triples
  }
  const Environment& e = scene.environment;
  h.vec(e.radiance).integer(int(e.type)).number(e.rotation_deg).number(e.scale).vec(e.sun_direction);
  if (e.equirect) {
    h.integer(e.equirect->width()).integer(e.equirect->height());
    h.floats(e.equirect->data());
  }
  return h.hex();
}

}  // namespace duo::suite
