#pragma once
// Sampling the scene's light for the integrators: the shading contract's hard
// lights (delta), their soft forms (a point or spot light with a radius is a
// sphere of uniform radiance I/(πr²), sampled by solid angle within its cone; a
// directional light with an angular radius is a disc of radiance E/(π sin²α),
// sampled uniformly within its cone), area lights (a quad of radiance L, sampled
// uniformly by area, emitting on its normal's side, cross(c2 − c0, c3 − c1), or
// both), and emissive triangles of meshes (sampled by area × luminance, emitting
// on both sides, as the Whitted integrator shows them).
//
// Area lights are seen through their emitting quad, the mesh the loader adds
// for each (TriangleMesh::area_light): rays find it in the BVH and area_hit()
// gives what it emits towards them, while NEE samples the light itself, so the
// mesh is left out of the emissive triangles and nothing is counted twice.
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

  bool has_emissive() const { return !emissive_.empty(); }
  // A sample of the emissive triangles seen from p.
  LightArrival sample_emissive(glm::vec3 p, float u_select, glm::vec2 u) const;
  // The pdf (per steradian from `from`) with which sample_emissive picks point `hit`
  // on triangle `triangle` of mesh `mesh`, whose unit geometric normal is ng.
  float emissive_pdf(std::uint32_t mesh, std::uint32_t triangle, glm::vec3 from, glm::vec3 hit, glm::vec3 ng) const;

  // What area light `light` sends back along `ray` (unit direction), whose BVH hit
  // on the light's quad is at distance t: its radiance on the emitting side(s),
  // and the pdf with which NEE would have sampled that point.
  AreaHit area_hit(std::size_t light, const embree::Ray& ray, float t) const;

 private:
  struct Emissive {
    std::uint32_t mesh, triangle;
    float area;
    glm::vec3 radiance;
    glm::vec3 v0, v1, v2;  // the triangle's vertices
    glm::vec3 ng;          // its unit normal, computed as sample_emissive would (FTZ/DAZ on)
  };
  struct Quad {
    glm::vec3 c[4];
    glm::vec3 normal;  // unit
    float area0, area;  // of the first triangle (c0 c1 c2), and of both
  };
  const Scene& scene_;
  std::vector<shading::LightParams> lights_;
  std::vector<Quad> quads_;              // per light; used for area lights only
  std::vector<Emissive> emissive_;
  std::vector<float> emissive_cdf_;      // normalized, emissive_cdf_.back() == 1
  std::vector<std::size_t> mesh_first_;  // mesh → index of its first entry in emissive_ (or npos)
};

}  // namespace duo::raytrace
