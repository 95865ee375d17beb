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
// closest hits for a coherent stream of rays (intersect_coherent: camera rays).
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
  // every call, as Embree requires (FACTS §2).
  Hit intersect(const Ray& ray) const;
  bool occluded(const Ray& ray) const;  // any hit in [tnear, tfar]
  // The closest hits of a batch of coherent rays (a tile's camera rays), traced
  // as one rtcIntersect1M stream with RTC_INTERSECT_CONTEXT_FLAG_COHERENT.
  // hits[i] is what intersect(rays[i]) returns. hits.size() must equal rays.size().
  void intersect_coherent(std::span<const Ray> rays, std::span<Hit> hits) const;

 private:
  Device* device_;
  RTCSceneTy* scene_ = nullptr;
  std::uint32_t geometry_count_ = 0;
};

}  // namespace duo::raytrace::embree
