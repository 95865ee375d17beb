// Numerical stability (issue 7): the grazing-sun sweep of the rasterizer's bias
// methods against an exact ray cast and the ray tracer's robust offsets, the
// watertightness of Embree's robust mode on shared edges and vertices, and
// degenerate input (zero-area triangles, duplicate vertices, a NaN vertex) in
// the OBJ loader and both backends. The exact ray cast is tests/raster/test_scenes.h's.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "common/scene/shapes.h"
#include "common/util/error.h"
#include "common/util/settings.h"
#include "raytrace/embree/device.h"
#include "raytrace/raytrace_renderer.h"
#include "tests/raster/test_scenes.h"
#include "tests/support/scene_builders.h"
#include "tests/support/temp_dir.h"

namespace duo::test {
namespace {

// ---------------------------------------------------------------- grazing sweep

constexpr float kElevations[] = {30.0f, 10.0f, 5.0f, 2.0f, 1.0f, 0.5f};
constexpr const char* kBiasMethods[] = {"none", "slope", "normal_offset", "slope+normal_offset", "receiver_plane"};
constexpr int kSize = 128;

// A 10 × 10 floor (object id 1) and a unit box resting on it (id 2), seen from
// straight above by a 60° camera at height 12, under a sun `elevation_deg` above
// the horizon whose azimuth is 30° off the x axis (so light rays run along
// neither the floor's diagonal nor the map's texel rows).
Scene grazing_scene(float elevation_deg) {
  Scene scene;
  scene.source = "stability_grazing";
  scene.camera = camera({0, 12, 0}, {0, 0, 0}, kSize, kSize, 60.0f, {0, 0, -1});
  add_mesh(scene, ground({0, 0, 0}, 5.0f), add_material(scene, diffuse(glm::vec3(0.7f))), "floor");
  add_mesh(scene, translated(make_box(glm::vec3(1.0f)), {2.0f, 0.5f, 1.0f}),
           add_material(scene, diffuse(glm::vec3(0.6f, 0.45f, 0.3f))), "box");
  const float e = glm::radians(elevation_deg), a = glm::radians(30.0f);
  scene.lights.push_back(
      directional("sun", {-std::cos(e) * std::cos(a), -std::sin(e), -std::cos(e) * std::sin(a)}, glm::vec3(3.0f)));
  scene.environment.radiance = glm::vec3(0.1f);
  return scene;
}

// Floor pixels (id 1, none of their 8 neighbours another object: silhouettes
// are judged by other tests) against the exact ray cast from each pixel's own
// depth. The floor faces the sun at every elevation (N·L = sin e > 0).
struct FloorVisibility {
  int judged = 0;
  int ambiguous = 0;         // not judged: a shadow boundary within 0.01 units
  int occluded = 0;          // the ray cast says shadowed
  int wrongly_shadowed = 0;  // the ray cast says lit, the image says shadowed (acne)
  int wrongly_lit = 0;       // the ray cast says shadowed, the image says lit
  double acne_rate() const { return judged ? double(wrongly_shadowed) / judged : 1.0; }
};

FloorVisibility floor_visibility(const Scene& scene, const Image& image) {
  const int id_c = image.channel("objectid"), vis_c = image.channel("visibility.sun");
  FloorVisibility r;
  for (int y = 1; y + 1 < image.height(); ++y)
    for (int x = 1; x + 1 < image.width(); ++x) {
      if (image.at(x, y, id_c) != 1.0f) continue;
      bool silhouette = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) silhouette |= image.at(x + dx, y + dy, id_c) != 1.0f;
      if (silhouette) continue;
      const std::optional<glm::vec3> p = pixel_position(scene, image, x, y);
      if (!p) continue;
      const float expected = ray_cast_visibility(scene, scene.lights[0], *p, {0, 1, 0});
      // Shadow boundaries running through the pixel's point: within 0.01 units
      // (a tenth of a pixel's 0.108) either answer is right, as the ray cast's
      // own origin offset (1e-4 of the scene's size along N) moves a boundary
      // by up to 1.4e-3 / tan e = 8e-3 units at 10° (at 5° and below the box's
      // far shadow edge is off the floor). Measured when written: a pixel column
      // at x = −3.40998 on the 10° shadow's far edge (x = −3.410) flipped there.
      bool ambiguous = false;
      for (glm::vec3 u : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)})
        ambiguous |= ray_cast_visibility(scene, scene.lights[0], *p + 0.01f * u, {0, 1, 0}) != expected;
      if (ambiguous) {
        ++r.ambiguous;
        continue;
      }
      const float got = image.at(x, y, vis_c);
      ++r.judged;
      r.occluded += expected == 0.0f;
      r.wrongly_shadowed += expected == 1.0f && got < 0.5f;
      r.wrongly_lit += expected == 0.0f && got >= 0.5f;
      if (std::getenv("DUO_TEST_VERBOSE") && (expected >= 0.5f) != (got >= 0.5f))
        std::printf("mismatch at %d,%d p (%.5f %.5f %.5f) exact %g got %g\n", x, y, p->x, p->y,
                    p->z, expected, got);
    }
  return r;
}

// The whole sweep, rendered once per process: [elevation][method].
const std::vector<std::vector<FloorVisibility>>& raster_sweep() {
  static const std::vector<std::vector<FloorVisibility>> table = [] {
    std::vector<std::vector<FloorVisibility>> t;
    std::printf("raster acne %% on the floor (lit by the exact ray cast, shadowed by the map), %d² pixels, 2048² map\n",
                kSize);
    std::printf("%10s", "elevation");
    for (const char* m : kBiasMethods) std::printf(" %20s", m);
    std::printf("\n");
    for (float e : kElevations) {
      const Scene scene = grazing_scene(e);
      t.emplace_back();
      std::printf("%9.1f°", e);
      for (const char* m : kBiasMethods) {
        t.back().push_back(floor_visibility(scene, render_raster(scene, {{"shadow.bias", m}}).image));
        std::printf(" %19.3f%%", 100.0 * t.back().back().acne_rate());
      }
      std::printf("   (%d floor pixels judged, %d shadowed, %d on a boundary)\n", t.back()[0].judged,
                  t.back()[0].occluded, t.back()[0].ambiguous);
    }
    return t;
  }();
  return table;
}

// Without bias every receiver compares its own depth with the map's copy of
// it, rounded to a texel: about half of a tilted floor loses. Bound: over 25 %
// acne at every elevation (measured when written: 48.8 % at 30° falling to
// 44.0 % at 0.5°).
TEST(StabilityGrazing, NoBiasShowsLargeAcneAtEveryElevation) {
  const auto& t = raster_sweep();
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_GT(t[i][0].judged, 7000) << kElevations[i] << "°";
    EXPECT_GT(t[i][0].occluded, 100) << kElevations[i] << "°: the box's shadow must be on the floor";
    EXPECT_GT(t[i][0].acne_rate(), 0.25) << kElevations[i] << "°";
  }
}

// The default (slope: polygon offset factor 2, units 4) scales with the floor's
// depth slope, which grows as cot e: it keeps up down to the lowest elevation
// swept, 0.5°. Bound: under 0.1 % of the judged floor pixels (8 of ~7900),
// room for the few pixels along the box's shadow edges that the hard map's
// texel quantisation may flip outside the 0.01-unit boundary band (its texels
// stretch by 1/sin e along the light on the floor); self-shadowing of the open
// floor would be tens of percent (the none column). Measured when written
// (llvmpipe, 2048² unorm24): 0.000 % at every elevation 30° … 0.5°.
TEST(StabilityGrazing, DefaultSlopeBiasStaysBelowBoundDownToHalfADegree) {
  const auto& t = raster_sweep();
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_LT(t[i][1].acne_rate(), 0.001) << kElevations[i] << "°";
}

// The ray tracer's robust shadow-ray offsets: no floor pixel lit by the exact
// ray cast is shadowed, and none shadowed by it is lit, at every elevation.
// Tolerance zero: both decide the same hard visibility from the same point.
TEST(StabilityGrazing, RayTracerShowsNoSelfShadowingAtAnyElevation) {
  std::printf("ray tracer on the floor: elevation → wrongly shadowed / wrongly lit / judged\n");
  for (float e : kElevations) {
    const Scene scene = grazing_scene(e);
    Settings settings;
    const FloorVisibility v = floor_visibility(scene, raytrace::render(scene, settings).image);
    std::printf("%9.1f°  %d / %d / %d (%d shadowed)\n", e, v.wrongly_shadowed, v.wrongly_lit, v.judged, v.occluded);
    EXPECT_GT(v.judged, 7000) << e << "°";
    EXPECT_GT(v.occluded, 100) << e << "°";
    EXPECT_EQ(v.wrongly_shadowed, 0) << e << "°";
    EXPECT_EQ(v.wrongly_lit, 0) << e << "°";
  }
}

// ------------------------------------------------------------- watertightness

// Rays from 3 units outside a closed mesh aimed at a point of one of its shared
// edges (a + u·(b − a) in float: on the edge to rounding, exactly on it for the
// box's axis-aligned edges) or exactly at a vertex, each entering the solid
// there. A ray "passes through" when its first hit is not at the target (t = 3
// to 1e-3): it misses, or it first hits the far side.
enum class Target { Edge, Vertex };

int pass_throughs(const TriangleMesh& mesh, bool robust, Target target, int rays, int* misses = nullptr) {
  raytrace::embree::Device device;
  raytrace::embree::Bvh bvh(device, {.robust = robust});
  bvh.add_triangles(mesh.positions, mesh.triangles);
  bvh.commit();
  std::uint32_t state = 2463534242u;
  auto next = [&state] {  // xorshift32: the same sequence everywhere
    state ^= state << 13, state ^= state >> 17, state ^= state << 5;
    return state;
  };
  auto unit = [&] { return float(next() >> 8) / float(1u << 24); };
  int through = 0;
  for (int i = 0; i < rays; ++i) {
    const glm::uvec3 t = mesh.triangles[next() % mesh.triangles.size()];
    const int e = int(next() % 3);
    const glm::vec3 a = mesh.positions[t[e]], b = mesh.positions[t[(e + 1) % 3]];
    const glm::vec3 p = target == Target::Vertex ? a : a + unit() * (b - a);
    // Both meshes are convex and centred on the origin: a ray towards a point
    // inside the inner half of the solid (|q| ≤ 0.25, well inside either mesh)
    // through p enters the solid at p and through no other point first.
    const glm::vec3 q = 0.25f * glm::vec3(unit() - 0.5f, unit() - 0.5f, unit() - 0.5f);
    const glm::vec3 d = glm::normalize(q - p);
    const glm::vec3 origin = p - 3.0f * d;
    const raytrace::embree::Hit hit = bvh.intersect({origin, d, 0.0f, raytrace::embree::kInfinity});
    through += !hit.found() || std::abs(hit.t - 3.0f) > 1e-3f;
    if (misses) *misses += !hit.found();
  }
  return through;
}

// Tolerance zero with the robust flag (RTC_SCENE_FLAG_ROBUST): a ray that
// passes through a wall is a background pixel inside an object. Without the
// flag the count is printed and must be non-zero on the sphere's edges, so that
// the test can tell the modes apart. Measured when written (Embree 3.13.5),
// 100k rays each, robust / plain: icosphere edges 0 / 4649, icosphere vertices
// 242 / 12209, box edges 0 / 1542, box vertices 0 / 5066.
//
// KNOWN GAP: rays aimed exactly at an icosphere vertex (6 triangles meeting at
// angles that are not axis-aligned) pass through in robust mode too, 0.24 %,
// all of them hitting the far side (none miss). Embree's robust mode is a
// Plücker test with each edge's sign shared by its two triangles: watertight
// along edges, but at a vertex the six edge signs, all ~0 there, may round to
// the same sign, and then none of the six triangles accepts the ray. Embree's
// maintainers confirm this (RenderKit/embree issues #174, #181, #381: "the ray
// shoots exactly at a vertex ... our robust intersector may shoot through";
// an epsilon "does not work in all situations either"). That case is asserted
// separately below, bounded, not zero.
TEST(StabilityWatertight, RaysAtSharedEdgesAndVerticesNeverPassThroughWithRobustFlag) {
  const TriangleMesh sphere = make_sphere(1.0f, 3);
  const TriangleMesh box = make_box(glm::vec3(1.0f));
  constexpr int kRays = 100000;
  for (const auto& [name, mesh] : {std::pair{"icosphere", &sphere}, std::pair{"box", &box}})
    for (Target target : {Target::Edge, Target::Vertex}) {
      const char* what = target == Target::Edge ? "edges" : "vertices";
      int robust_misses = 0;
      const int robust = pass_throughs(*mesh, true, target, kRays, &robust_misses);
      const int plain = pass_throughs(*mesh, false, target, kRays);
      std::printf("watertight: %s %s, %d rays: %d pass through robust (%d miss), %d without the flag\n", name, what,
                  kRays, robust, robust_misses, plain);
      if (mesh == &sphere && target == Target::Vertex) continue;  // the known gap, below
      EXPECT_EQ(robust, 0) << name << " " << what;
    }
  EXPECT_GT(pass_throughs(sphere, false, Target::Edge, kRays), 0);
}

// The known gap above, kept from growing: at most 0.5 % of the rays aimed at
// icosphere vertices pass through in robust mode (measured 242 of 100k, about
// half the bound), against 12 % without the flag. Should Embree fix it, tighten
// this to zero.
TEST(StabilityWatertight, RobustModeLeaksAtIcosphereVerticesOnlyRarely) {
  const TriangleMesh sphere = make_sphere(1.0f, 3);
  EXPECT_LE(pass_throughs(sphere, true, Target::Vertex, 100000), 500);
  EXPECT_GT(pass_throughs(sphere, false, Target::Vertex, 100000), 5000);
}

// ------------------------------------------------------------ degenerate input

// The channels both backends write, compared bit for bit.
bool same_pixels(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height()) return false;
  for (const char* name : {"R", "G", "B", "depth", "objectid", "visibility.sun"}) {
    const int ca = a.channel(name), cb = b.channel(name);
    for (int y = 0; y < a.height(); ++y)
      for (int x = 0; x < a.width(); ++x) {
        const float va = a.at(x, y, ca), vb = b.at(x, y, cb);
        if (std::memcmp(&va, &vb, sizeof(float)) != 0) return false;
      }
  }
  return true;
}

bool all_finite(const Image& image) {
  for (float v : image.data())
    if (!std::isfinite(v)) return false;
  return true;
}

// The box of grazing_scene(30) with three zero-area triangles added: one with
// a repeated index, one between two duplicate vertices (distinct indices, the
// same position), one through three distinct collinear points.
Scene with_degenerate_triangles(Scene scene) {
  TriangleMesh& box = scene.meshes[1];
  const auto n = std::uint32_t(box.positions.size());
  box.positions.push_back(box.positions[2]);  // n: a duplicate of vertex 2
  box.normals.push_back(box.normals[2]);
  for (float s : {0.0f, 0.25f, 0.5f}) {       // n+1 … n+3: collinear, on the box's top edge
    box.positions.push_back(glm::vec3(1.5f + s, 1.0f, 0.5f));
    box.normals.push_back(glm::vec3(0, 1, 0));
  }
  box.triangles.insert(box.triangles.begin(), glm::uvec3(0, 0, 1));
  box.triangles.push_back(glm::uvec3(2, n, 3));
  box.triangles.push_back(glm::uvec3(n + 1, n + 2, n + 3));
  return scene;
}

// Zero-area triangles cannot be hit or rasterised: the ray tracer drops them,
// the rasterizer draws them and GL produces no fragment; both count them
// (the "<backend>.degenerate_triangles" metadata is the message). Both images
// must be the clean scene's bit for bit (the ray tracer's primitive ids must
// still map back to the right triangles).
TEST(StabilityDegenerate, ZeroAreaTrianglesAndDuplicateVerticesChangeNoPixel) {
  const Scene clean = grazing_scene(30.0f);
  const Scene dirty = with_degenerate_triangles(clean);
  Settings s1, s2;
  const RenderResult rt_clean = raytrace::render(clean, s1);
  const RenderResult rt_dirty = raytrace::render(dirty, s2);
  EXPECT_EQ(rt_clean.image.metadata.at("raytrace.degenerate_triangles"), "0");
  EXPECT_EQ(rt_dirty.image.metadata.at("raytrace.degenerate_triangles"), "3");
  EXPECT_TRUE(same_pixels(rt_clean.image, rt_dirty.image));
  const RenderResult raster_clean = render_raster(clean, {}), raster_dirty = render_raster(dirty, {});
  EXPECT_EQ(raster_clean.image.metadata.at("raster.degenerate_triangles"), "0");
  EXPECT_EQ(raster_dirty.image.metadata.at("raster.degenerate_triangles"), "3");
  EXPECT_TRUE(same_pixels(raster_clean.image, raster_dirty.image));
}

// A non-finite vertex in a mesh built in code (a NaN or an infinity in the
// position or the normal of vertex 0 of the box). Both backends refuse it
// before any work with the same InputError (common/scene/mesh_check.h),
// naming the shape, the vertex and what is wrong: drawn, GL would silently
// drop the triangles through it, and Embree leave them out of its BVH.
TEST(StabilityDegenerate, NonFiniteVertexIsRefusedByBothBackendsNamingTheShapeAndVertex) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (const bool normal : {false, true})
    for (const float bad : {nan, inf, -inf}) {
      Scene scene = grazing_scene(30.0f);
      (normal ? scene.meshes[1].normals : scene.meshes[1].positions)[0].y = bad;
      for (const char* backend : {"raytrace", "raster"}) {
        try {
          Settings settings;
          if (std::string(backend) == "raytrace")
            raytrace::render(scene, settings);
          else
            render_raster(scene, {});
          ADD_FAILURE() << backend << ": rendered a scene with a non-finite vertex";
        } catch (const InputError& e) {
          const std::string what = e.what();
          EXPECT_NE(what.find("shape '" + scene.meshes[1].name + "' vertex 0 is not finite: " +
                              (normal ? "normal" : "position")),
                    std::string::npos)
              << backend << ": " << what;
        }
      }
    }
}

// OBJ vertices that are not finite floats. A number that overflows float
// (±1e39) is refused with an InputError naming the file and "non-finite". The
// texts "nan" and "inf" never reach the mesh as such: tinyobjloader reads a
// number it cannot parse as 0, silently (measured when written: "v nan 1 0"
// loads as (0, 1, 0), no message; a loader gap, reported, not fixed here), so
// for them the test accepts an InputError or a mesh of finite positions.
class StabilityDegenerateObj : public TempDirTest {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const std::filesystem::path path = dir / name;
    std::ofstream(path) << text;
    return path;
  }
};

// A vertex or normal that is not a finite number — written as an overflowing
// literal or as the words nan / inf, which tinyobjloader alone reads as 0 — is
// an InputError naming the file and its line (load_obj checks the text).
TEST_F(StabilityDegenerateObj, NonFiniteVertexIsRejectedNamingTheFileAndLine) {
  int n = 0;
  for (const char* v : {"1e39", "-1e39", "nan", "inf"})
    for (const char* tag : {"v", "vn"}) {
      const std::string text = std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n") + tag + " " + v + " 1 0\nf 1 2 3\n";
      const std::filesystem::path path = write("bad" + std::to_string(n++) + ".obj", text);
      try {
        load_obj(path);
        ADD_FAILURE() << tag << " " << v << ": loaded without an error";
      } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path.string() + ":5"), std::string::npos) << what;
        EXPECT_NE(what.find("non-finite"), std::string::npos) << what;
      }
    }
}

// An OBJ with a zero-area face (a repeated vertex) and a face over two
// duplicate vertices loads (faces are unshared after triangulation), every
// normal is a finite unit vector, and the ray tracer drops both faces.
TEST_F(StabilityDegenerateObj, ZeroAreaFacesLoadWithFiniteNormalsAndTheRayTracerDropsThem) {
  const std::filesystem::path path = write("degenerate.obj",
                                           "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv 1 0 1\n"
                                           "f 1 3 2\nf 1 4 3\nf 1 1 2\nf 3 5 4\n");
  const TriangleMesh mesh = load_obj(path);
  ASSERT_EQ(mesh.triangles.size(), 4u);
  for (glm::vec3 n : mesh.normals) {
    EXPECT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
  }
  Scene scene = grazing_scene(30.0f);
  scene.meshes[0] = mesh;
  scene.meshes[0].name = "obj";
  scene.meshes[0].object_id = 1;
  scene.meshes[0].material = 0;
  Settings settings;
  const RenderResult r = raytrace::render(scene, settings);
  EXPECT_EQ(r.image.metadata.at("raytrace.degenerate_triangles"), "2");
  EXPECT_TRUE(all_finite(r.image));
  EXPECT_TRUE(all_finite(render_raster(scene, {}).image));
}


}  // namespace
}  // namespace duo::test
