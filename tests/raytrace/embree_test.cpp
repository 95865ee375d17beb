// The Embree wrapper (raytrace/embree/device.h): queries, and the watertightness
// that is the reason the backend turns on RTC_SCENE_FLAG_ROBUST.
#include "raytrace/embree/device.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/camera.h"
#include "common/scene/scene_loader.h"
#include "common/scene/shapes.h"
#include "common/util/error.h"
#include "tests/support/scene_builders.h"

namespace duo::raytrace {
namespace {

TEST(EmbreeDevice, ReportsItsVersion) {
  embree::Device device;
  EXPECT_EQ(device.version(), "3.13.5");
  EXPECT_NO_THROW(device.check("nothing"));
}

// An Embree error (here: an index buffer of 2^40 triangles, 13 TB, which
// Embree cannot allocate; the wrapper never reads past the one real triangle,
// as it copies only into buffers Embree did allocate) becomes a RuntimeFailure
// naming the call, Embree's error code and its message.
TEST(EmbreeDevice, ErrorsBecomeExceptionsWithTheDeviceErrorString) {
  embree::Device device;
  embree::Bvh bvh(device, {});
  const std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<glm::uvec3> triangles = {{0, 1, 2}};
  try {
    bvh.add_triangles(positions, std::span<const glm::uvec3>(triangles.data(), std::size_t(1) << 40));
    bvh.commit();
    FAIL() << "no error reported";
  } catch (const RuntimeFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Embree error during"), std::string::npos) << what;
    // The code (RTC_ERROR_INVALID_ARGUMENT, by its name) and Embree's message ("buffer too large" in 3.13).
    EXPECT_NE(what.find("adding a triangle geometry: invalid argument: "), std::string::npos) << what;
  }
}

TEST(EmbreeBvh, ClosestHitAndAnyHit) {
  embree::Device device;
  embree::Bvh bvh(device, {});
  const TriangleMesh near = test::translated(make_box(glm::vec3(1)), {0, 0, -5});
  const TriangleMesh far = test::translated(make_box(glm::vec3(1)), {0, 0, -10});
  EXPECT_EQ(bvh.add_triangles(near.positions, near.triangles), 0u);
  EXPECT_EQ(bvh.add_triangles(far.positions, far.triangles), 1u);
  bvh.commit();

  const embree::Hit hit = bvh.intersect({{0, 0, 0}, {0, 0, -1}, 0.0f, embree::kInfinity});
  ASSERT_TRUE(hit.found());
  EXPECT_EQ(hit.geometry, 0u);
  EXPECT_FLOAT_EQ(hit.t, 4.5f);  // the near box's front face
  EXPECT_GT(std::fabs(glm::normalize(hit.ng).z), 0.999f);
  EXPECT_FALSE(bvh.intersect({{0, 0, 0}, {0, 1, 0}, 0.0f, embree::kInfinity}).found());
  // tnear past the near box: the far one.
  EXPECT_EQ(bvh.intersect({{0, 0, 0}, {0, 0, -1}, 6.0f, embree::kInfinity}).geometry, 1u);
  EXPECT_TRUE(bvh.occluded({{0, 0, 0}, {0, 0, -1}, 0.0f, 20.0f}));
  EXPECT_FALSE(bvh.occluded({{0, 0, 0}, {0, 0, -1}, 0.0f, 4.0f}));  // the segment ends before the box
}

// Rays from inside a closed icosphere aimed exactly at points on its edges; the
// number that escape through the shared edges.
int edge_leaks(bool robust, int rays) {
  const TriangleMesh sphere = make_sphere(1.0f, 4);
  embree::Device device;
  embree::Bvh bvh(device, {.robust = robust});
  bvh.add_triangles(sphere.positions, sphere.triangles);
  bvh.commit();
  std::uint32_t state = 12345;
  auto next = [&state] {  // xorshift32: the same sequence on every platform
    state ^= state << 13, state ^= state >> 17, state ^= state << 5;
    return state;
  };
  auto unit = [&] { return float(next() >> 8) / float(1u << 24); };
  int leaks = 0;
  for (int i = 0; i < rays; ++i) {
    const glm::uvec3 t = sphere.triangles[next() % sphere.triangles.size()];
    const int e = int(next() % 3);
    const glm::vec3 a = sphere.positions[t[e]], b = sphere.positions[t[(e + 1) % 3]];
    const glm::vec3 target = a + unit() * (b - a);
    const glm::vec3 origin = 0.5f * glm::vec3(unit() - 0.5f, unit() - 0.5f, unit() - 0.5f);
    leaks += !bvh.intersect({origin, target - origin, 0.0f, embree::kInfinity}).found();
  }
  return leaks;
}

TEST(EmbreeBvh, RobustModeIsWatertightAlongSharedEdges) {
  // Tolerance: zero leaks in robust mode. Control: Embree's default test lets
  // several percent of these rays through (measured: ~6 %), so the assertion can
  // fail and the flag's ~15 % cost buys something. (Rays aimed exactly at a
  // vertex still leak at ~1 % in robust mode: Embree's Plücker test is watertight
  // along edges, not at vertices; a pixel ray passing within rounding distance of
  // a vertex is rare enough to accept.)
  EXPECT_EQ(edge_leaks(true, 200000), 0);
  EXPECT_GT(edge_leaks(false, 200000), 1000);
}

}  // namespace
}  // namespace duo::raytrace

namespace duo::raytrace {
namespace {

// Camera rays go to Embree as one coherent rtcIntersectNp stream per tile
// (Bvh::intersect on CoherentRays); the image must be the one single rays
// (Bvh::intersect) give. The Cornell box plus a finely tessellated sphere (the
// bench scene), every pixel centre and a jittered ray per pixel, in streams of
// 64 and of odd lengths: every field of every hit equal bit for bit.
TEST(EmbreeBvh, CoherentStreamGivesTheSingleRayImageBitForBit) {
  Scene scene = load_scene(std::string(DUO_SCENES_DIR) + "/cornell-box.json");
  const Bounds3 b = scene.bounds();
  TriangleMesh sphere = make_sphere(0.2f * glm::length(b.extent()), 5);
  for (glm::vec3& p : sphere.positions) p += b.center();
  scene.meshes.push_back(std::move(sphere));
  embree::Device device;
  embree::Bvh bvh(device, {});
  for (const TriangleMesh& mesh : scene.meshes) bvh.add_triangles(mesh.positions, mesh.triangles);
  bvh.commit();

  const int size = 160;
  const PrimaryRays camera(scene.camera);
  const float scale_x = float(scene.camera.width) / float(size), scale_y = float(scene.camera.height) / float(size);
  std::vector<embree::Ray> rays;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      rays.push_back({scene.camera.position, camera.direction((x + 0.5f) * scale_x, (y + 0.5f) * scale_y), 0.0f,
                      embree::kInfinity});
      const float jx = float((x * 7919 + y * 104729) % 1000) / 1000.0f, jy = float((x * 31 + y * 1237) % 1000) / 1000.0f;
      rays.push_back({scene.camera.position, camera.direction((x + jx) * scale_x, (y + jy) * scale_y), 0.0f,
                      embree::kInfinity});
    }
  std::vector<embree::Hit> single, streamed(rays.size()), odd(rays.size());
  for (const embree::Ray& ray : rays) single.push_back(bvh.intersect(ray));
  // Streams of `length` rays (0: the odd lengths 1, 5, 9, …, 61, 1, …), the hits copied out.
  auto stream = [&](std::vector<embree::Hit>& hits, std::size_t length) {
    embree::CoherentRays batch(scene.camera.position);
    for (std::size_t first = 0, n = length ? length : 1; first < rays.size(); first += n, n = length ? length : (n + 3) % 64 + 1) {
      const int count = int(std::min(n, rays.size() - first));
      for (int i = 0; i < count; ++i) batch.set_direction(i, rays[first + std::size_t(i)].direction);
      bvh.intersect(batch, count);
      for (int i = 0; i < count; ++i) hits[first + std::size_t(i)] = batch.hit(i);
    }
  };
  stream(streamed, embree::CoherentRays::kCapacity);
  stream(odd, 0);
  device.check("the test's queries");

  auto same = [](const embree::Hit& a, const embree::Hit& c) {
    return std::bit_cast<std::uint32_t>(a.t) == std::bit_cast<std::uint32_t>(c.t) &&
           std::bit_cast<std::uint32_t>(a.ng.x) == std::bit_cast<std::uint32_t>(c.ng.x) &&
           std::bit_cast<std::uint32_t>(a.ng.y) == std::bit_cast<std::uint32_t>(c.ng.y) &&
           std::bit_cast<std::uint32_t>(a.ng.z) == std::bit_cast<std::uint32_t>(c.ng.z) &&
           std::bit_cast<std::uint32_t>(a.u) == std::bit_cast<std::uint32_t>(c.u) &&
           std::bit_cast<std::uint32_t>(a.v) == std::bit_cast<std::uint32_t>(c.v) && a.geometry == c.geometry &&
           a.primitive == c.primitive;
  };
  int found = 0, differ = 0, differ_odd = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    found += single[i].found();
    differ += !same(single[i], streamed[i]);
    differ_odd += !same(single[i], odd[i]);
  }
  EXPECT_GT(found, int(rays.size()) / 2);  // the box fills the view
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(differ_odd, 0);
}

}  // namespace
}  // namespace duo::raytrace

namespace duo::raytrace {
namespace {

TEST(EmbreeBvh, OcclusionPacketsAgreeWithSingleRaysForEveryCount) {
  // From points inside the Cornell box, rays in every direction with finite
  // and infinite tfar: each packet size (1-16 rays, so each of the 4-, 8- and
  // 16-wide packets with idle lanes) gives occluded() of each ray.
  const Scene scene = load_scene(std::string(DUO_SCENES_DIR) + "/cornell-box.json");
  embree::Device device;
  embree::Bvh bvh(device, {});
  for (const TriangleMesh& mesh : scene.meshes) bvh.add_triangles(mesh.positions, mesh.triangles);
  bvh.commit();
  const Bounds3 b = scene.bounds();
  std::vector<embree::Ray> rays;
  for (int k = 0; k < 640; ++k) {
    const float u = float((k * 7919) % 1000) / 1000.0f, v = float((k * 104729) % 1000) / 1000.0f;
    const float phi = 6.2831853f * u, z = 2.0f * v - 1.0f, r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const glm::vec3 origin = b.min + (b.max - b.min) * glm::vec3(0.2f + 0.6f * u, 0.1f + 0.8f * v, 0.5f);
    rays.push_back({origin, {r * std::cos(phi), r * std::sin(phi), z}, 0.0f, k % 3 ? embree::kInfinity : 50.0f});
  }
  std::size_t blocked = 0, traced = 0;
  for (int count = 1; count <= 16; ++count)
    for (std::size_t first = 0; first + std::size_t(count) <= rays.size(); first += std::size_t(count)) {
      bool packet[16];
      bvh.occluded(&rays[first], count, packet);
      for (int i = 0; i < count; ++i) {
        const bool single = bvh.occluded(rays[first + std::size_t(i)]);
        ASSERT_EQ(packet[i], single) << "ray " << first + std::size_t(i) << " in a packet of " << count;
        blocked += single;
        ++traced;
      }
    }
  device.check("the test's queries");
  // Both outcomes occur: the open front lets some rays out, the walls stop the rest.
  EXPECT_GT(blocked, 0u);
  EXPECT_LT(blocked, traced);
}

}  // namespace
}  // namespace duo::raytrace
