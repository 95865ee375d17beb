// The three integrators against analytic answers (furnace identities: an
// enclosure of emission Le and albedo ρ is Le/(1 − ρ)): path-tracer furnace
// and closed-sphere tests, Monte Carlo convergence, ambient occlusion of a plane and
// of a wall's foot, mirror reflection of an emitter, determinism, the registry
// and the sample loop's bookkeeping. Images are small and spp low so the whole
// file runs in seconds on two cores.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/area_light.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "raytrace/embree/scene_build.h"
#include "raytrace/integrators/ao.h"
#include "raytrace/raytrace_renderer.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"
#include "test_scene.h"

namespace duo::test {
namespace {

double grey(const Image& image, int x, int y) {
  const glm::vec3 b = beauty(image, x, y);
  return (double(b.x) + b.y + b.z) / 3.0;
}

// A convex object (a cube: flat faces, so shading and geometric normals agree and
// no cosine sample is lost below a facet) under a uniform environment.
Scene furnace_scene(glm::vec3 albedo, glm::vec3 env) {
  Scene scene;
  scene.camera = camera({0, 0, 4}, {0, 0, 0}, 16, 16);
  scene.environment.radiance = env;
  add_mesh(scene, make_box(glm::vec3(1.5f)), add_material(scene, diffuse(albedo)), "cube");
  return scene;
}

TEST(PathTracer, FurnaceConvexLambertianReflectsAlbedoTimesEnvironment) {
  // Bound: per pixel |v − ρL| ≤ 4σ + 1e-5·L, σ² the variance channel. A convex
  // object's cosine-sampled bounce always escapes, so every path carries exactly
  // ρL (σ = 0) and the check is float rounding, 1e-5 relative.
  const float env = 0.8f;
  for (float rho : {1.0f, 0.6f}) {
    const Image image = render_with(furnace_scene(glm::vec3(rho), glm::vec3(env)), "pathtrace", {{"spp", 16}}).image;
    int cube = 0;
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        const bool hit = value(image, x, y, "objectid") == 1.0f;
        cube += hit;
        const double want = hit ? rho * env : env;
        EXPECT_NEAR(grey(image, x, y), want, 4.0 * std::sqrt(value(image, x, y, "variance")) + 1e-5 * env)
            << "rho " << rho << " (" << x << ", " << y << ")";
      }
    EXPECT_GT(cube, 40);
  }
}

// Inside a closed sphere every surface element sees every other with the
// same form factor, dA/(4πR²) (the cosines at both ends are r/2R), so a cap
// of area fraction f emitting Le (emitters reflect nothing) and the rest of
// albedo ρ give the diffuse part, after N reflections at most,
//   L_N = Le·f·ρ·Σ_{k<N} (ρ(1 − f))^k,
// and the cap Le. With max_depth N (integrators/path.cpp: N = the most
// reflections) the image's diffuse pixels converge to L_N.
TEST(PathTracer, ClosedSphereSumsTheBouncesUpToMaxDepth) {
  const float le = 1.0f, rho = 0.6f;
  const TriangleMesh sphere = make_sphere(1.0f, 4);
  TriangleMesh cap = sphere, rest = sphere;  // the same vertices; the triangles split at y = 0.5
  cap.triangles.clear();
  rest.triangles.clear();
  double cap_area = 0.0, total_area = 0.0;
  for (const glm::uvec3& t : sphere.triangles) {
    const glm::vec3 a = sphere.positions[t.x], b = sphere.positions[t.y], c = sphere.positions[t.z];
    const double area = 0.5 * glm::length(glm::cross(glm::dvec3(b - a), glm::dvec3(c - a)));
    total_area += area;
    const bool in_cap = (a.y + b.y + c.y) / 3.0f > 0.5f;
    (in_cap ? cap : rest).triangles.push_back(t);
    cap_area += in_cap ? area : 0.0;
  }
  const double f = cap_area / total_area;
  Scene scene;
  scene.camera = camera({0.1f, 0.05f, 0}, {0.3f, 0.4f, -1}, 16, 16, 120.0f);
  add_mesh(scene, rest, add_material(scene, diffuse(glm::vec3(rho))), "walls");
  add_emitter(scene, cap, glm::vec3(le), "cap");
  for (int n : {0, 1, 3, 8}) {
    const Image image = render_with(scene, "pathtrace", {{"spp", 256}, {"pathtrace.max_depth", n}}).image;
    // Bound: the mean of the diffuse pixels within 5σ of L_N (σ² = Σ variance /
    // pixels²) plus 2e-3·Le for the flat facets (a facet's normal is up to 2°
    // off the radius its form factors assume) and float sums; σ = 0 for N = 0.
    // The cap's pixels are Le exactly.
    double mean = 0.0, var = 0.0;
    int pixels = 0, cap_pixels = 0;
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        if (value(image, x, y, "objectid") == 2.0f) {
          ++cap_pixels;
          EXPECT_NEAR(grey(image, x, y), le, 1e-6) << "the emitter reflects nothing, max_depth " << n;
          continue;
        }
        mean += grey(image, x, y);
        var += value(image, x, y, "variance");
        ++pixels;
      }
    ASSERT_GT(pixels, 50);
    ASSERT_GT(cap_pixels, 20);
    mean /= pixels;
    var /= double(pixels) * pixels;
    const double q = rho * (1.0 - f);
    const double want = le * f * rho * (1.0 - std::pow(q, n)) / (1.0 - q);
    EXPECT_NEAR(mean, want, 5.0 * std::sqrt(var) + 2e-3 * le) << "max_depth " << n;
    RecordProperty("closed_sphere_depth_" + std::to_string(n), std::to_string(mean) + " vs " + std::to_string(want));
  }
}

TEST(PathTracer, MseFallsAsOneOverSpp) {
  // Unbiased with independent samples: MSE ∝ spp^-1 (a mean of n independent samples has variance σ²/n). MSE is measured
  // against a 1024-spp reference of another seed, minus the reference's own
  // variance (from its variance channel), since E[(X − R)²] = Var X + Var R.
  // Bound: least-squares slope of log MSE vs log spp over 2…128 in [−1.1, −0.9];
  // with 576 pixels each MSE is ~±6 %, the slope ±0.03.
  Scene scene;
  scene.camera = camera({0, 2.5f, 4}, {0, 0.5f, 0}, 24, 24);
  scene.environment.radiance = glm::vec3(0.3f);
  add_mesh(scene, ground({0, 0, 0}, 6), add_material(scene, diffuse(glm::vec3(0.5f))), "floor");
  add_mesh(scene, translated(make_box(glm::vec3(1.2f)), {0, 0.6f, 0}), add_material(scene, diffuse(glm::vec3(0.7f))), "box");
  scene.lights.push_back(directional("sun", {0.5f, -1, -0.3f}, glm::vec3(2)));
  const Image ref = render_with(scene, "pathtrace", {{"spp", 1024}, {"seed", 7}}).image;
  double ref_var = 0.0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 24; ++x) ref_var += value(ref, x, y, "variance") / 576.0;
  std::vector<double> lx, ly;
  for (int spp : {2, 8, 32, 128}) {
    const Image image = render_with(scene, "pathtrace", {{"spp", spp}, {"seed", 1}}).image;
    double mse = 0.0;
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 24; ++x) mse += std::pow(grey(image, x, y) - grey(ref, x, y), 2) / 576.0;
    lx.push_back(std::log(double(spp)));
    ly.push_back(std::log(mse - ref_var));
  }
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) mx += lx[i] / lx.size(), my += ly[i] / ly.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) sxy += (lx[i] - mx) * (ly[i] - my), sxx += (lx[i] - mx) * (lx[i] - mx);
  const double slope = sxy / sxx;
  RecordProperty("mse_slope", std::to_string(slope));
  EXPECT_GE(slope, -1.1);
  EXPECT_LE(slope, -0.9);
}

// --- ambient occlusion --------------------------------------------------------

TriangleMesh wall_at_x0(float half) {  // the plane x = 0, facing +x, y in [0, 2·half]
  return make_quad({glm::vec3(0, 0, half), glm::vec3(0, 0, -half), glm::vec3(0, 2 * half, -half),
                    glm::vec3(0, 2 * half, half)});
}

// The mean and standard error of the grey beauty over pixels that see object `id`.
std::pair<double, double> mean_and_error(const Image& image, float id) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (value(image, x, y, "objectid") == id) {
        const double v = grey(image, x, y);
        sum += v, sum2 += v * v, ++n;
      }
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

TEST(PathTracer, SphereLightGivesTheAnalyticIrradiance) {
  // A sphere light (a disk of solid angle π(r/D)² seen from the point) of radiance L, radius r, at distance D above a
  // surface, wholly above its horizon, gives E = πL(r/D)²·cos α. With L = I/(πr²)
  // that is I·cos α/D², the point light's irradiance. A small camera looking
  // straight down at a floor of albedo ρ right below the light (cos α ≈ 1 over the
  // view): radiance ρ/π·I·cos α/D² per pixel. Direct light only (max_depth 1).
  // Bound: the image mean within 3 standard errors of the analytic mean.
  Scene scene;
  scene.camera = camera({0, 1, 0}, {0, 0, 0}, 16, 16, 10.0f, {0, 0, -1});
  add_mesh(scene, ground({0, 0, 0}, 50.0f), add_material(scene, diffuse(glm::vec3(0.5f))), "floor");
  Light bulb = point("bulb", {0, 4, 0}, glm::vec3(32.0f));
  bulb.radius = 1.0f;
  scene.lights.push_back(bulb);
  const Image image = render_with(scene, "pathtrace", {{"spp", 64}, {"pathtrace.max_depth", 1}}).image;
  double analytic = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const glm::vec3 d = pixel_direction(scene.camera, x, y);
      const glm::vec3 p = scene.camera.position + (1.0f / -d.y) * d;
      const glm::vec3 to = bulb.position - p;
      analytic += 0.5 / M_PI * 32.0 * (to.y / glm::length(to)) / glm::dot(to, to);
    }
  analytic /= 256;
  const auto [mean, error] = mean_and_error(image, 1.0f);
  EXPECT_GT(error, 0.0);  // the sphere is sampled: there is noise to bound
  EXPECT_NEAR(mean, analytic, 3 * error);
}

TEST(PathTracer, AreaLightFromASceneFileIsCountedOnce) {
  // The loader adds an emitting quad for each area light; the path tracer sees it
  // through the BVH and samples the light by NEE, and must not add both. Its
  // direct light (max_depth 1) must equal Whitted's, which samples the light
  // only. Bound: the floor's mean within 3 combined standard errors.
  const char* text = R"({"format": "duorender-scene", "version": 1,
    "camera": {"position": [0, 3, 6], "look_at": [0, 0, 0], "vfov_deg": 50, "width": 32, "height": 24},
    "materials": {"white": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
    "shapes": [{"type": "quad", "name": "floor", "material": "white",
                "corners": [[-4, 0, -4], [-4, 0, 4], [4, 0, 4], [4, 0, -4]]}],
    "lights": [{"type": "area", "name": "panel", "radiance": [4, 4, 4],
                "corners": [[-1, 2, -1], [1, 2, -1], [1, 2, 1], [-1, 2, 1]]}]})";
  const Scene scene = parse_scene(nlohmann::json::parse(text), "area.json");
  ASSERT_EQ(scene.meshes.size(), 2u);
  ASSERT_EQ(scene.meshes[1].area_light, 0);
  const Image path = render_with(scene, "pathtrace", {{"spp", 32}, {"pathtrace.max_depth", 1}}).image;
  const Image whitted = render_with(scene, "raytrace", {{"raytrace.light_samples", 32}}).image;
  const auto [pm, pe] = mean_and_error(path, 1.0f);
  const auto [wm, we] = mean_and_error(whitted, 1.0f);
  EXPECT_GT(pm, 0.0);
  EXPECT_NEAR(pm, wm, 3 * std::hypot(pe, we) + 1e-6);
  // The camera is above the panel, which emits downwards only: its back is black.
  EXPECT_EQ(mean_and_error(path, 2.0f).first, 0.0);
  EXPECT_EQ(mean_and_error(whitted, 2.0f).first, 0.0);
}

TEST(AmbientOcclusion, PlaneAloneIsUnoccludedAndWallFootMatchesTheDiskSegment) {
  // Maths: cosine-weighted directions about +y project (Malley) to points
  // uniform on the unit disk of their (x, z) components. Next to an infinite
  // wall x = 0 at distance a, direction d hits it iff d_x < 0, at distance
  // a/|d_x|; within radius R iff d_x < −c, c = a/R. The occluded fraction is the
  // disk segment x < −c over the disk: (acos c − c√(1 − c²))/π, so
  //   AO = 1 − (acos c − c√(1 − c²))/π;  at the foot (R = ∞, c = 0) AO = 1/2.
  // Bound: 0.012 = 3 binomial σ at 16384 rays (√(¼/16384) = 0.0039); the
  // jittered strata only lower the error. The 1e4 half-size makes the plane and
  // the wall "infinite" to 1e-4 of the solid angle.
  raytrace::embree::Device device;
  Scene scene;
  add_mesh(scene, ground({0, 0, 0}, 1e4f), add_material(scene, diffuse(glm::vec3(0.5f))), "floor");
  {
    const raytrace::SceneBvh bvh = raytrace::build_scene_bvh(device, scene);
    EXPECT_EQ(raytrace::ambient_occlusion(bvh, {3, 0, 2}, {0, 1, 0}, raytrace::embree::kInfinity, 4096, 1), 1.0);
  }
  add_mesh(scene, wall_at_x0(1e4f), 0, "wall");
  const raytrace::SceneBvh bvh = raytrace::build_scene_bvh(device, scene);
  const double foot = raytrace::ambient_occlusion(bvh, {1e-3f, 0, 0}, {0, 1, 0}, raytrace::embree::kInfinity, 16384, 2);
  EXPECT_NEAR(foot, 0.5, 0.012);
  const double c = 0.5;
  const double want = 1.0 - (std::acos(c) - c * std::sqrt(1 - c * c)) / M_PI;  // 0.8045
  const double near = raytrace::ambient_occlusion(bvh, {0.5f, 0, 0}, {0, 1, 0}, 1.0f, 16384, 3);
  EXPECT_NEAR(near, want, 0.012);
  RecordProperty("ao_foot", std::to_string(foot));
  RecordProperty("ao_c0.5", std::to_string(near) + " vs " + std::to_string(want));
}

TEST(AmbientOcclusion, IntegratorWritesAoAndGreyBeauty) {
  // An open plane: every ray escapes, ao = 1 exactly; the beauty is (ao, ao, ao).
  Scene scene;
  scene.camera = camera({0, 3, 3}, {0, 0, 0}, 8, 8);
  add_mesh(scene, ground({0, 0, 0}, 1e3f), add_material(scene, diffuse(glm::vec3(0.5f))), "floor");
  const Image image = render_with(scene, "ao", {{"spp", 8}, {"ao.radius", 5.0}}).image;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      EXPECT_EQ(value(image, x, y, "ao"), 1.0f);
      EXPECT_EQ(beauty(image, x, y), glm::vec3(1.0f));
    }
}

// --- Whitted ------------------------------------------------------------------

TEST(Whitted, MirrorShowsTheEmitterTimesReflectance) {
  // A mirror floor under a large emitter: the reflected ray meets the emitter,
  // so reflection = beauty = reflectance · radiance. Tolerance 4 ulps: one product.
  const glm::vec3 reflectance(0.9f, 0.7f, 0.5f), radiance(3, 4, 5);
  Scene scene;
  scene.camera = camera({0, 2, 2}, {0, 0, 0}, 8, 8);
  add_mesh(scene, ground({0, 0, 0}, 3), add_material(scene, mirror(reflectance)), "floor");
  add_emitter(scene, ground({0, 10, 0}, 100), radiance, "sky_lamp");
  const Image image = render_with(scene, "raytrace", {}).image;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      ASSERT_EQ(value(image, x, y, "objectid"), 1.0f);
      const glm::vec3 want = reflectance * radiance;
      for (int k = 0; k < 3; ++k) {
        EXPECT_FLOAT_EQ(value(image, x, y, std::string("reflection.") + "RGB"[k]), want[k]);
        EXPECT_FLOAT_EQ(beauty(image, x, y)[k], want[k]);
      }
    }
  // max_depth 0: the mirror falls back to the environment (0 here).
  const Image flat = render_with(scene, "raytrace", {{"raytrace.max_depth", 0}}).image;
  EXPECT_EQ(beauty(flat, 4, 4), glm::vec3(0.0f));
}

TEST(Whitted, SoftPointLightGivesPartialVisibilityAtAShadowEdge) {
  // A sphere light of radius 0.5 above a plane with a thin wall: pixels along
  // the penumbra get 0 < visibility < 1; a hard light (radius 0) never does.
  Scene scene;
  scene.camera = camera({0, 6, 0.01f}, {0, 0, 0}, 32, 32);
  add_mesh(scene, ground({0, 0, 0}, 5), add_material(scene, diffuse(glm::vec3(0.5f))), "floor");
  add_mesh(scene, translated(make_box({0.2f, 1.0f, 4.0f}), {0, 0.5f, 0}), 0, "wall");
  scene.lights.push_back(point("bulb", {-1, 2, 0}, glm::vec3(10)));
  auto partial = [&](const Image& image) {
    int n = 0;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        const float v = value(image, x, y, "visibility.bulb");
        n += v > 0.0f && v < 1.0f;
      }
    return n;
  };
  EXPECT_EQ(partial(render_with(scene, "raytrace", {}).image), 0);
  scene.lights[0].radius = 0.5f;
  EXPECT_GT(partial(render_with(scene, "raytrace", {}).image), 10);
}

// --- all integrators ------------------------------------------------------------

Scene busy_scene() {
  Scene scene;
  scene.camera = camera({0, 4, 8}, {0, 0.5f, 0}, 37, 21);  // not multiples of the tile
  // An equirect sky (importance-sampled by the path tracer) with one bright texel.
  scene.environment = equirect_environment(
      16, 8, [](int x, int y) { return x == 5 && y == 2 ? glm::vec3(40.0f) : glm::vec3(0.1f, 0.1f, 0.15f); });
  add_mesh(scene, ground({0, 0, 0}, 10), add_material(scene, diffuse(glm::vec3(0.7f))), "floor");
  add_mesh(scene, translated(make_sphere(1.0f, 3), {-1.5f, 1, 0}), add_material(scene, mirror(glm::vec3(0.9f))), "ball");
  add_mesh(scene, translated(make_box(glm::vec3(1.2f)), {1.5f, 0.6f, 0}), add_material(scene, diffuse({0.8f, 0.2f, 0.1f})), "box");
  add_mesh(scene, translated(make_sphere(0.5f, 2), {0, 0.5f, 1.5f}),
           add_material(scene, phong({0.4f, 0.3f, 0.2f}, {0.5f, 0.5f, 0.5f}, 40.0f)), "shiny");
  add_emitter(scene, translated(make_box({3, 0.1f, 0.5f}), {0, 3, -2}), {5, 5, 4}, "lamp");
  scene.lights.push_back(directional("sun", {0.4f, -1, -0.3f}, {2, 2, 1.8f}));
  scene.lights.back().angular_radius_deg = 2.0f;
  scene.lights.push_back(spot("spot", {0, 5, 2}, {0, -1, -0.4f}, {30, 25, 20}, 15, 30));
  scene.lights.back().radius = 0.2f;
  Light area;
  area.name = "panel";
  area.type = LightType::Area;
  area.corners = {glm::vec3(-1, 4, -1), glm::vec3(1, 4, -1), glm::vec3(1, 4, 1), glm::vec3(-1, 4, 1)};
  area.radiance = glm::vec3(2);
  area.two_sided = true;
  scene.lights.push_back(area);
  add_emitter_lights(scene);  // the panel's quad
  return scene;
}

TEST(Integrators, BitIdenticalForOneAndTwoThreads) {
  // Exact: every sample's randomness is Rng(pixel, sample index, seed). The
  // scene has every material (phong included) and an equirect environment.
  const Scene scene = busy_scene();
  for (const char* name : {"raytrace", "ao", "pathtrace"}) {
    const std::vector<std::pair<std::string, nlohmann::json>> sets = {{"aa", 2}, {"spp", 2}};
    const Image one = render_with(scene, name, sets, 1).image;
    EXPECT_TRUE(bit_identical(one, render_with(scene, name, sets, 2).image)) << name;
    EXPECT_EQ(one.metadata.at("raytrace.nonfinite_samples"), "0") << name;
    EXPECT_EQ(one.metadata.at("raytrace.samples_per_pixel"), name == std::string("ao") ? "4" : "8");
  }
}

TEST(Integrators, RegistryAndSettingsAreChecked) {
  const Scene scene = busy_scene();
  EXPECT_THROW(render_with(scene, "photonmap", {}), InputError);
  EXPECT_THROW(render_with(scene, "pathtrace", {{"pathtrace.maxdepth", 3}}), InputError);  // a typo
  EXPECT_THROW(render_with(scene, "raytrace", {{"raytrace.offset", "naive:"}}), InputError);
  EXPECT_THROW(render_with(scene, "raytrace", {{"aa", 0}}), InputError);
  EXPECT_THROW(render_with(scene, "raytrace", {{"aa", 2.5}}), InputError);  // not truncated to 2, as the rasterizer
  EXPECT_NO_THROW(render_with(scene, "raytrace", {{"raytrace.robust", false}, {"raytrace.offset", "naive:1e-3"}}));
}

TEST(Integrators, DegenerateTrianglesAreDroppedAndCounted) {
  Scene scene = furnace_scene(glm::vec3(0.5f), glm::vec3(1.0f));
  const Image before = render_with(scene, "raytrace", {}).image;
  TriangleMesh& cube = scene.meshes[0];
  cube.triangles.insert(cube.triangles.begin(), glm::uvec3(0, 0, 1));  // zero area, before the real ones
  cube.triangles.push_back(glm::uvec3(2, 2, 2));
  const Image after = render_with(scene, "raytrace", {}).image;
  EXPECT_EQ(after.metadata.at("raytrace.degenerate_triangles"), "2");
  EXPECT_TRUE(bit_identical(before, after));  // primitive ids map back to the right triangles
}

TEST(Integrators, AaOneIsThePixelCentreAndAaTwoAveragesFourSamples) {
  const Scene scene = busy_scene();
  const Image centre = render_with(scene, "raytrace", {}).image;
  EXPECT_EQ(centre.metadata.at("raytrace.samples_per_pixel"), "1");
  EXPECT_EQ(render_with(scene, "raytrace", {{"aa", 2}}).image.metadata.at("raytrace.samples_per_pixel"), "4");
  // Primary ray of pixel (x, y) through its centre: the depth equals the single-ray one.
  EXPECT_TRUE(bit_identical(centre, render_with(scene, "raytrace", {{"aa", 1}, {"seed", 0}}).image));
}

TEST(Integrators, AaSamplesTheStratumCentresOfTheRasterizersSupersamplingGrid) {
  // aa = 2 at W×H must average exactly the samples of a 2W×2H render (its pixel
  // centres are the strata's centres): the pattern raster's aa = 2 renders.
  // Depth may differ only by the rounding of the two film → direction mappings
  // (float ulps, ~1e-7); a jittered or shifted sample moves it by ~1e-2 on the
  // sloped walls. Measured when written: identical (difference 0).
  Scene scene = busy_scene();
  const Image aa2 = render_with(scene, "raytrace", {{"aa", 2}}).image;
  scene.camera.width *= 2;
  scene.camera.height *= 2;
  const Image fine = render_with(scene, "raytrace", {}).image;
  const int depth = aa2.find_channel("depth");
  int compared = 0;
  for (int y = 0; y < aa2.height(); ++y)
    for (int x = 0; x < aa2.width(); ++x) {
      float mean = 0.0f;
      for (int k = 0; k < 4; ++k) mean += fine.pixel(2 * x + k % 2, 2 * y + k / 2)[depth] / 4.0f;
      const float got = aa2.pixel(x, y)[depth];
      if (!(std::isfinite(mean) && mean > 0.0f)) continue;
      ASSERT_NEAR(got, mean, 1e-4f * mean) << x << "," << y;
      ++compared;
    }
  EXPECT_GT(compared, aa2.width() * aa2.height() / 2);
}

}  // namespace
}  // namespace duo::test
