#pragma once
// Sampling the scene's light for the integrators: the shading contract's hard
// lights (delta), their soft forms (a point or spot light with a radius is a
// sphere of uniform radiance I/(πr²), sampled by solid angle within its cone; a
// directional light with an angular radius is a disc of radiance E/(π sin²α),
// sampled uniformly within its cone), and area lights: every emitter of the
// scene (common/scene/area_light.h), a mesh of radiance L sampled uniformly by
// area, emitting towards its normal (a flat one-sided light) or on both sides
// of each triangle.
//
// An area light is seen through its emitting mesh (TriangleMesh::area_light):
// rays find it in the BVH and area_hit() gives what it emits towards them,
// while NEE samples the light itself, and MIS weighs the two.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/scene.h"
#include "common/shading/shading.h"
#include "raytrace/embree/device.h"

namespace duo::raytrace {

// One sample of light arriving at a point.
struct LightArrival {
  bool valid = false;       // false: nothing arrives (back of the light, p inside it, outside a spot's cone)
  glm::vec3 wi{0.0f};       // unit, from p towards the light
  bool infinite = false;    // directional: the shadow ray goes to infinity
  glm::vec3 target{0.0f};   // the sampled point on the light, when not infinite
  glm::vec3 weight{0.0f};   // radiance / pdf (W/m² on a surface facing wi); for delta lights the irradiance
  float pdf = 0.0f;         // per steradian; 0 for a delta light (no MIS)
};

// A ray's hit on an area light's quad.
struct AreaHit {
  int light = -1;           // index into Scene::lights, -1 for none
  float t = embree::kInfinity;
  glm::vec3 radiance{0.0f};
  float pdf = 0.0f;         // of NEE sampling this point, per steradian from the ray origin
};

class SceneLights {
 public:
  explicit SceneLights(const Scene& scene);

  std::size_t size() const { return lights_.size(); }
  // Whether light i is a delta light (its one shadow ray decides, as in the Whitted integrator).
  bool is_hard(std::size_t i) const;
  // The shading contract's sample of light i at p (its centre for soft lights).
  shading::LightSample centre_sample(std::size_t i, glm::vec3 p) const;
  // A sample of light i seen from p, u uniform in [0,1)².
  LightArrival sample(std::size_t i, glm::vec3 p, glm::vec2 u) const;

  // What area light `light` sends back along `ray` (unit direction), whose BVH hit
  // on the light's mesh is at distance t with unit geometric normal ng (either
  // orientation): `radiance`, the emitter's at the hit (material_at's, its
  // emissive map applied), on the emitting side(s), and the pdf with which
  // NEE would have sampled that point.
  AreaHit area_hit(std::size_t light, const embree::Ray& ray, float t, glm::vec3 ng, glm::vec3 radiance) const;

 private:
  struct EmitterTriangle {
    glm::vec3 v0, v1, v2;
    glm::vec3 ng;  // unit, cross(v1 − v0, v2 − v0)
    glm::vec2 uv0{0.0f}, uv1{0.0f}, uv2{0.0f};  // with an emissive map
  };
  struct Emitter {  // an area light's mesh
    const Material* material = nullptr;      // its emissive map and radiance factor, when it has a map
    std::vector<EmitterTriangle> triangles;  // those of non-zero area
    std::vector<float> cdf;                  // by area, normalized: cdf.back() == 1
    float area = 0.0f;                       // world units²
  };
  // Whether light i emits from a point whose unit triangle normal is ng
  // towards unit direction `out`, and with what cosine (> 0 when it does).
  float emission_cosine(std::size_t i, glm::vec3 ng, glm::vec3 out) const;

  const Scene& scene_;
  std::vector<shading::LightParams> lights_;
  std::vector<Emitter> emitters_;  // per light; used for area lights only
};

}  // namespace duo::raytrace
