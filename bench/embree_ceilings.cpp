#include "bench/embree_ceilings.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <type_traits>
#include <vector>

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <xmmintrin.h>

#include "common/util/error.h"

namespace duo::bench {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

struct EmbreeScene {
  RTCDevice device = rtcNewDevice(nullptr);
  RTCScene scene = nullptr;
  explicit EmbreeScene(const Scene& s) {
    if (!device) throw RuntimeFailure("bench: rtcNewDevice failed");
    scene = rtcNewScene(device);
    // The renderer's own build flag (watertight traversal), so ratios compare like with like.
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    for (const TriangleMesh& m : s.meshes) {
      if (m.triangles.empty()) continue;
      RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                            3 * sizeof(float), m.positions.size()));
      for (std::size_t i = 0; i < m.positions.size(); ++i)
        for (int k = 0; k < 3; ++k) v[3 * i + k] = m.positions[i][k];
      auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), m.triangles.size()));
      for (std::size_t i = 0; i < m.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k) t[3 * i + k] = m.triangles[i][k];
      rtcCommitGeometry(g);
      rtcAttachGeometry(scene, g);
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene);
  }
  ~EmbreeScene() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
  }
};

void set_ray(RTCRay& r, glm::vec3 o, glm::vec3 d, float tnear) {
  r.org_x = o.x, r.org_y = o.y, r.org_z = o.z, r.dir_x = d.x, r.dir_y = d.y, r.dir_z = d.z;
  r.tnear = tnear, r.tfar = kInf, r.time = 0, r.mask = 0xFFFFFFFFu, r.id = 0, r.flags = 0;
}

// One cosine-distributed direction about n from a per-pixel hash.
glm::vec3 cosine_direction(glm::vec3 n, unsigned seed) {
  auto hash = [](unsigned s) {
    s ^= s >> 16, s *= 0x7feb352du, s ^= s >> 15, s *= 0x846ca68bu, s ^= s >> 16;
    return float(s >> 8) / float(1u << 24);
  };
  const float u1 = hash(seed), u2 = hash(seed * 747796405u + 1u);
  const float r = std::sqrt(u1), phi = 6.2831853f * u2;
  const glm::vec3 t = std::abs(n.x) > 0.5f ? glm::normalize(glm::cross(n, {0, 1, 0})) : glm::normalize(glm::cross(n, {1, 0, 0}));
  const glm::vec3 b = glm::cross(n, t);
  return glm::normalize(r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(std::max(0.0f, 1 - u1)) * n);
}

// Mrays/s of one timed run: by the wall clock, and by the summed time of the
// tiles divided by the thread count.
struct TiledRate {
  double wall, thread_clock;
};

// Runs body over 8×8 tiles in parallel, FTZ/DAZ on.
TiledRate timed_tiles(int w, int h, std::size_t rays, const std::function<void(int, int)>& tile) {
  const int tx = (w + 7) / 8, ty = (h + 7) / 8;
  std::atomic<long long> tile_ns{0};
  const auto start = std::chrono::steady_clock::now();
  tbb::parallel_for(0, tx * ty, [&](int i) {
    const auto tile_start = std::chrono::steady_clock::now();
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    tile((i % tx) * 8, (i / tx) * 8);
    tile_ns.fetch_add(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - tile_start)
                          .count(),
                      std::memory_order_relaxed);
  });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double thread_s = double(tile_ns.load()) * 1e-9 / double(tbb::this_task_arena::max_concurrency());
  return {double(rays) / s * 1e-6, double(rays) / thread_s * 1e-6};
}

}  // namespace

std::vector<RayThroughput> embree_ceilings(const Scene& s, int runs, const std::function<void(int round)>& after_round) {
  const EmbreeScene es(s);
  const int w = s.camera.width, h = s.camera.height;
  const PrimaryRays camera(s.camera);
  std::vector<glm::vec3> dirs(std::size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) dirs[std::size_t(y) * w + x] = camera.direction(x + 0.5f, y + 0.5f);
  const glm::vec3 eye = s.camera.position;

  // Primary hits and their incoherent rays, found once.
  std::vector<glm::vec3> origins(dirs.size()), bounce(dirs.size());
  std::vector<std::uint8_t> hit(dirs.size(), 0);
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    RTCRayHit rh;
    set_ray(rh.ray, eye, dirs[i], 0.0f);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(es.scene, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    glm::vec3 n = glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
    if (glm::dot(n, dirs[i]) > 0) n = -n;
    hit[i] = 1;
    origins[i] = eye + rh.ray.tfar * dirs[i] + 1e-3f * n;
    bounce[i] = cosine_direction(n, unsigned(i));
  }
  const std::size_t n_primary = dirs.size(), n_bounce = std::size_t(std::count(hit.begin(), hit.end(), 1));

  auto primary_single = [&](int x0, int y0) {
    RTCIntersectContext c;
    rtcInitIntersectContext(&c);
    for (int y = y0; y < std::min(y0 + 8, h); ++y)
      for (int x = x0; x < std::min(x0 + 8, w); ++x) {
        RTCRayHit rh;
        set_ray(rh.ray, eye, dirs[std::size_t(y) * w + x], 0.0f);
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(es.scene, &c, &rh);
      }
  };
  // Packets of 4 × (N/4) pixels, N = 8 or 16.
  auto primary_packets = [&]<int N>(int x0, int y0) {
    using RayHitN = std::conditional_t<N == 8, RTCRayHit8, RTCRayHit16>;
    RTCIntersectContext c;
    rtcInitIntersectContext(&c);
    for (int by = y0; by < std::min(y0 + 8, h); by += N / 4)
      for (int bx = x0; bx < std::min(x0 + 8, w); bx += 4) {
        alignas(64) RayHitN rh;
        alignas(64) int valid[N];
        for (int k = 0; k < N; ++k) {
          const int x = bx + k % 4, y = by + k / 4;
          valid[k] = x < w && y < h ? -1 : 0;
          const glm::vec3 d = valid[k] ? dirs[std::size_t(y) * w + x] : glm::vec3(0, 0, 1);
          rh.ray.org_x[k] = eye.x, rh.ray.org_y[k] = eye.y, rh.ray.org_z[k] = eye.z;
          rh.ray.dir_x[k] = d.x, rh.ray.dir_y[k] = d.y, rh.ray.dir_z[k] = d.z;
          rh.ray.tnear[k] = 0, rh.ray.tfar[k] = kInf, rh.ray.time[k] = 0, rh.ray.mask[k] = 0xFFFFFFFFu;
          rh.ray.id[k] = 0, rh.ray.flags[k] = 0, rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        }
        if constexpr (N == 8)
          rtcIntersect8(valid, es.scene, &c, &rh);
        else
          rtcIntersect16(valid, es.scene, &c, &rh);
      }
  };
  auto primary_stream = [&](int x0, int y0) {
    RTCIntersectContext c;
    rtcInitIntersectContext(&c);
    c.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    RTCRayHit rays[64];
    unsigned m = 0;
    for (int y = y0; y < std::min(y0 + 8, h); ++y)
      for (int x = x0; x < std::min(x0 + 8, w); ++x) {
        set_ray(rays[m].ray, eye, dirs[std::size_t(y) * w + x], 0.0f);
        rays[m++].hit.geomID = RTC_INVALID_GEOMETRY_ID;
      }
    rtcIntersect1M(es.scene, &c, rays, m, sizeof(RTCRayHit));
  };
  auto primary_soa_stream = [&](int x0, int y0) {
    RTCIntersectContext c;
    rtcInitIntersectContext(&c);
    c.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    struct Soa {
      alignas(64) float ox[64], oy[64], oz[64], tnear[64], dx[64], dy[64], dz[64], time[64], tfar[64];
      alignas(64) unsigned mask[64], id[64], flags[64];
      alignas(64) float ngx[64], ngy[64], ngz[64], u[64], v[64];
      alignas(64) unsigned prim[64], geom[64], inst[64];
    } soa;
    unsigned m = 0;
    for (int y = y0; y < std::min(y0 + 8, h); ++y)
      for (int x = x0; x < std::min(x0 + 8, w); ++x, ++m) {
        const glm::vec3 d = dirs[std::size_t(y) * w + x];
        soa.ox[m] = eye.x, soa.oy[m] = eye.y, soa.oz[m] = eye.z, soa.tnear[m] = 0.0f;
        soa.dx[m] = d.x, soa.dy[m] = d.y, soa.dz[m] = d.z, soa.time[m] = 0.0f, soa.tfar[m] = kInf;
        soa.mask[m] = 0xFFFFFFFFu, soa.id[m] = 0, soa.flags[m] = 0, soa.geom[m] = RTC_INVALID_GEOMETRY_ID;
      }
    RTCRayHitNp rh{{soa.ox, soa.oy, soa.oz, soa.tnear, soa.dx, soa.dy, soa.dz, soa.time, soa.tfar, soa.mask, soa.id,
                    soa.flags},
                   {soa.ngx, soa.ngy, soa.ngz, soa.u, soa.v, soa.prim, soa.geom, {soa.inst}}};
    rtcIntersectNp(es.scene, &c, &rh, m);
  };
  auto incoherent = [&](bool occlusion) {
    return [&, occlusion](int x0, int y0) {
      RTCIntersectContext c;
      rtcInitIntersectContext(&c);
      for (int y = y0; y < std::min(y0 + 8, h); ++y)
        for (int x = x0; x < std::min(x0 + 8, w); ++x) {
          const std::size_t i = std::size_t(y) * w + x;
          if (!hit[i]) continue;
          RTCRayHit rh;
          set_ray(rh.ray, origins[i], bounce[i], 0.0f);
          if (occlusion) {
            rtcOccluded1(es.scene, &c, &rh.ray);
          } else {
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(es.scene, &c, &rh);
          }
        }
    };
  };

  struct Case {
    const char* name;
    std::function<void(int, int)> tile;
    std::size_t rays;
  };
  const std::vector<Case> cases = {
      {"primary rtcIntersect1", primary_single, n_primary},
      {"primary rtcIntersect8 (4x2 packets)", [&](int x, int y) { primary_packets.operator()<8>(x, y); }, n_primary},
      {"primary rtcIntersect16 (4x4 packets)", [&](int x, int y) { primary_packets.operator()<16>(x, y); }, n_primary},
      {"primary rtcIntersect1M (64-ray streams)", primary_stream, n_primary},
      {"primary rtcIntersectNp (64-ray SoA streams)", primary_soa_stream, n_primary},
      {"incoherent closest hit rtcIntersect1", incoherent(false), n_bounce},
      {"incoherent occlusion rtcOccluded1", incoherent(true), n_bounce},
  };
  std::vector<RayThroughput> out;
  std::vector<int> repeats;
  for (const Case& c : cases) {
    timed_tiles(w, h, c.rays, c.tile);  // warm-up
    out.push_back({c.name, {}, {}});
    repeats.push_back(c.rays == n_primary ? std::max(runs, kShortRuns) : runs);
  }
  // Round r times each case that still has runs to do, then hands over to after_round(r).
  const int rounds = *std::max_element(repeats.begin(), repeats.end());
  for (int r = 0; r < rounds; ++r) {
    for (std::size_t k = 0; k < cases.size(); ++k)
      if (r < repeats[k]) {
        const TiledRate rate = timed_tiles(w, h, cases[k].rays, cases[k].tile);
        out[k].runs.push_back(rate.wall);
        out[k].thread_clock_runs.push_back(rate.thread_clock);
      }
    if (after_round) after_round(r);
  }
  for (RayThroughput& t : out) t.mrays_per_s = run_stats(t.runs);
  return out;
}

}  // namespace duo::bench
