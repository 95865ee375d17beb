#pragma once
// The one wrapper around Embree's C API. Every rtc* call of the backend lives in
// device.cpp, so the rest of the code never sees an Embree type and moving to
// Embree 4 (renamed intersect contexts, new rtcIntersect1 arguments, no ray
// streams) touches that file only.
//
// Device: an Embree device whose single error callback records the first error;
// check() turns it into duo::RuntimeFailure. The callback does not throw itself:
// it is called from inside Embree's C API, which exceptions must not cross.
//
// Bvh: triangle geometries committed into one Embree scene, answering
// closest-hit (intersect) and any-hit (occluded) queries for single rays, and
// closest hits for a coherent stream of rays (CoherentRays: camera rays).
#include <atomic>
#include <cstdint>
#include <limits>
#include <mutex>
#include <span>
#include <string>

#include <glm/glm.hpp>

struct RTCDeviceTy;  // Embree's opaque handles (the same names in Embree 3 and 4)
struct RTCSceneTy;

namespace duo::raytrace::embree {

inline constexpr std::uint32_t kInvalidId = 0xFFFFFFFFu;  // RTC_INVALID_GEOMETRY_ID
inline constexpr float kInfinity = std::numeric_limits<float>::infinity();

// A ray segment origin + t·direction, t in [tnear, tfar]. t is measured in units of
// |direction|, so with a unit direction it is a distance.
struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};
  float tnear = 0.0f;
  float tfar = kInfinity;
};

// The closest hit of a ray, in Embree's conventions.
struct Hit {
  float t = kInfinity;        // ray parameter of the hit
  glm::vec3 ng{0.0f};         // geometric normal, unnormalized, either orientation
  float u = 0.0f, v = 0.0f;   // barycentrics: p = (1-u-v)·v0 + u·v1 + v·v2
  std::uint32_t geometry = kInvalidId;   // id returned by Bvh::add_triangles
  std::uint32_t primitive = kInvalidId;  // triangle index within that geometry

  bool found() const { return geometry != kInvalidId; }
};

// Up to 64 rays from one origin (a tile's camera rays) in the structure-of-arrays
// layout Embree's ray streams read, so a batch is filled and its hits are read
// with no conversion. Origin, tnear, time, mask, id and flags are written once,
// here: Embree writes only tfar and the hit fields.
class CoherentRays {
 public:
  static constexpr int kCapacity = 64;
  explicit CoherentRays(glm::vec3 origin);
  // Ray i goes from the origin along d over [0, ∞).
  void set_direction(int i, glm::vec3 d) {
    dir_x_[i] = d.x, dir_y_[i] = d.y, dir_z_[i] = d.z;
    tfar_[i] = kInfinity;
    geometry_[i] = kInvalidId;
  }
  Ray ray(int i) const { return {{org_x_[i], org_y_[i], org_z_[i]}, {dir_x_[i], dir_y_[i], dir_z_[i]}, 0.0f, kInfinity}; }
  // After Bvh::intersect: ray i's closest hit.
  Hit hit(int i) const {
    if (geometry_[i] == kInvalidId) return {};
    return {tfar_[i], {ng_x_[i], ng_y_[i], ng_z_[i]}, u_[i], v_[i], geometry_[i], primitive_[i]};
  }

 private:
  friend class Bvh;
  alignas(64) float org_x_[kCapacity], org_y_[kCapacity], org_z_[kCapacity], tnear_[kCapacity];
  alignas(64) float dir_x_[kCapacity], dir_y_[kCapacity], dir_z_[kCapacity], time_[kCapacity], tfar_[kCapacity];
  alignas(64) std::uint32_t mask_[kCapacity], id_[kCapacity], flags_[kCapacity];
  alignas(64) float ng_x_[kCapacity], ng_y_[kCapacity], ng_z_[kCapacity], u_[kCapacity], v_[kCapacity];
  alignas(64) std::uint32_t primitive_[kCapacity], geometry_[kCapacity], instance_[kCapacity];
};

class Device {
 public:
  Device();
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  // Throws RuntimeFailure("Embree error during <what>: ...") when Embree has
  // reported an error since the device was made.
  void check(const char* what) const;
  // The library's version, e.g. "3.13.5".
  std::string version() const;

 private:
  friend class Bvh;
  static void on_error(void* user, int code, const char* message);

  RTCDeviceTy* device_ = nullptr;
  std::atomic<bool> failed_{false};  // read per check() without the lock
  mutable std::mutex mutex_;
  std::string first_error_;          // guarded by mutex_
};

struct BvhOptions {
  // RTC_SCENE_FLAG_ROBUST: watertight ray/triangle test and conservative traversal
  // (~5–15 % slower). See scene_build.cpp for why the backend turns it on.
  bool robust = true;
};

class Bvh {
 public:
  Bvh(Device& device, const BvhOptions& options);
  ~Bvh();
  Bvh(Bvh&& other) noexcept;
  Bvh& operator=(Bvh&&) = delete;
  Bvh(const Bvh&) = delete;

  // Copies the triangles into a new Embree geometry and returns its id; ids are
  // 0, 1, 2, … in the order of the calls.
  std::uint32_t add_triangles(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles);
  // Builds the hierarchy; queries are valid afterwards. Throws on an Embree error.
  void commit();

  // Thread-safe after commit(). They set mask, flags, tnear, tfar and geomID on
  // every call, as Embree requires (Embree 3 API manual, RTCRay/RTCHit: masks
  // are compiled on, geomID must start invalid).
  Hit intersect(const Ray& ray) const;
  bool occluded(const Ray& ray) const;  // any hit in [tnear, tfar]
  // The first `count` (≤ 16) of `rays` as one packet (rtcOccluded4, 8 or
  // 16, the narrowest that holds them): occluded[i] is what occluded(rays[i]) returns.
  void occluded(const Ray* rays, int count, bool* occluded) const;
  // The closest hits of the first `count` rays of a coherent batch (a tile's
  // camera rays), traced as one rtcIntersectNp stream with
  // RTC_INTERSECT_CONTEXT_FLAG_COHERENT. rays.hit(i) is what intersect(rays.ray(i)) returns.
  void intersect(CoherentRays& rays, int count) const;

 private:
  Device* device_;
  RTCSceneTy* scene_ = nullptr;
  std::uint32_t geometry_count_ = 0;
};

}  // namespace duo::raytrace::embree
