#include "raytrace/embree/device.h"

#include <algorithm>
#include <cstring>
#include <utility>

#include <embree3/rtcore.h>

#include "common/util/error.h"

namespace duo::raytrace::embree {
namespace {

const char* error_name(int code) {
  switch (RTCError(code)) {
    case RTC_ERROR_NONE: return "none";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "unrecognised error code";
}

}  // namespace

// --- Device -----------------------------------------------------------------

Device::Device() {
  // No "threads=N": Embree's TBB tasking then runs its BVH build in the caller's
  // task_arena, which is where the renderer sets the thread count. (A thread
  // count here would install a process-wide tbb::global_control.)
  device_ = rtcNewDevice("verbose=0");
  if (!device_)
    throw RuntimeFailure(std::string("Embree: rtcNewDevice failed: ") + error_name(rtcGetDeviceError(nullptr)));
  rtcSetDeviceErrorFunction(
      device_, [](void* user, RTCError code, const char* message) { on_error(user, int(code), message); }, this);
}

Device::~Device() { rtcReleaseDevice(device_); }

void Device::on_error(void* user, int code, const char* message) {
  auto* self = static_cast<Device*>(user);
  std::lock_guard lock(self->mutex_);
  if (self->first_error_.empty())
    self->first_error_ = std::string(error_name(code)) + (message ? std::string(": ") + message : "");
  self->failed_.store(true, std::memory_order_release);
}

void Device::check(const char* what) const {
  if (!failed_.load(std::memory_order_acquire)) return;
  std::lock_guard lock(mutex_);
  throw RuntimeFailure(std::string("Embree error during ") + what + ": " + first_error_);
}

std::string Device::version() const {
  return std::to_string(rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_VERSION_MAJOR)) + "." +
         std::to_string(rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_VERSION_MINOR)) + "." +
         std::to_string(rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_VERSION_PATCH));
}

// --- Bvh --------------------------------------------------------------------

Bvh::Bvh(Device& device, const BvhOptions& options) : device_(&device) {
  scene_ = rtcNewScene(device.device_);
  device.check("rtcNewScene");
  rtcSetSceneFlags(scene_, options.robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
  // MEDIUM is Embree's default; HIGH (spatial splits) bought 3.5 % on the bench's
  // path tracer only without ROBUST, which ignores it (measured with Embree 3.13.5).
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);
}

Bvh::~Bvh() {
  if (scene_) rtcReleaseScene(scene_);
}

Bvh::Bvh(Bvh&& other) noexcept
    : device_(other.device_), scene_(std::exchange(other.scene_, nullptr)), geometry_count_(other.geometry_count_) {}

std::uint32_t Bvh::add_triangles(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles) {
  RTCGeometry geometry = rtcNewGeometry(device_->device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree-allocated buffers rather than shared ones: Embree reads vertices with
  // 16-byte loads and needs padding after the last one, which a std::vector of
  // glm::vec3 does not promise.
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float), positions.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0,
                                                                 RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles.size()));
  if (vertices && indices) {
    std::memcpy(vertices, positions.data(), positions.size_bytes());
    std::memcpy(indices, triangles.data(), triangles.size_bytes());
  }
  rtcCommitGeometry(geometry);
  // Explicit ids: the caller's geometry → mesh table relies on them being dense.
  rtcAttachGeometryByID(scene_, geometry, geometry_count_);
  rtcReleaseGeometry(geometry);  // the scene holds its own reference
  device_->check("adding a triangle geometry");
  return geometry_count_++;
}

void Bvh::commit() {
  rtcCommitScene(scene_);
  device_->check("rtcCommitScene (BVH build)");
}

namespace {

void fill_query(RTCRayHit& query, const Ray& ray) {
  query.ray.org_x = ray.origin.x;
  query.ray.org_y = ray.origin.y;
  query.ray.org_z = ray.origin.z;
  query.ray.dir_x = ray.direction.x;
  query.ray.dir_y = ray.direction.y;
  query.ray.dir_z = ray.direction.z;
  query.ray.tnear = ray.tnear;
  query.ray.tfar = ray.tfar;
  query.ray.time = 0.0f;
  query.ray.mask = 0xFFFFFFFFu;  // masks are compiled in: 0 would hit nothing
  query.ray.id = 0;
  query.ray.flags = 0;
  query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  query.hit.primID = RTC_INVALID_GEOMETRY_ID;
  query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

Hit hit_of(const RTCRayHit& query) {
  Hit hit;
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.t = query.ray.tfar;
  hit.ng = {query.hit.Ng_x, query.hit.Ng_y, query.hit.Ng_z};
  hit.u = query.hit.u;
  hit.v = query.hit.v;
  hit.geometry = query.hit.geomID;
  hit.primitive = query.hit.primID;
  return hit;
}

}  // namespace

Hit Bvh::intersect(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit query;
  fill_query(query, ray);
  rtcIntersect1(scene_, &context, &query);
  return hit_of(query);
}

CoherentRays::CoherentRays(glm::vec3 origin) {
  for (int i = 0; i < kCapacity; ++i) {
    org_x_[i] = origin.x, org_y_[i] = origin.y, org_z_[i] = origin.z;
    tnear_[i] = 0.0f, time_[i] = 0.0f;
    mask_[i] = 0xFFFFFFFFu, id_[i] = 0, flags_[i] = 0;
    instance_[i] = kInvalidId;
    set_direction(i, {0.0f, 0.0f, -1.0f});
  }
}

void Bvh::intersect(CoherentRays& rays, int count) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  RTCRayHitNp stream{{rays.org_x_, rays.org_y_, rays.org_z_, rays.tnear_, rays.dir_x_, rays.dir_y_, rays.dir_z_,
                      rays.time_, rays.tfar_, rays.mask_, rays.id_, rays.flags_},
                     {rays.ng_x_, rays.ng_y_, rays.ng_z_, rays.u_, rays.v_, rays.primitive_, rays.geometry_,
                      {rays.instance_}}};
  rtcIntersectNp(scene_, &context, &stream, unsigned(count));
}

bool Bvh::occluded(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay query;
  query.org_x = ray.origin.x;
  query.org_y = ray.origin.y;
  query.org_z = ray.origin.z;
  query.dir_x = ray.direction.x;
  query.dir_y = ray.direction.y;
  query.dir_z = ray.direction.z;
  query.tnear = ray.tnear;
  query.tfar = ray.tfar;
  query.time = 0.0f;
  query.mask = 0xFFFFFFFFu;
  query.id = 0;
  query.flags = 0;
  rtcOccluded1(scene_, &context, &query);
  // Embree marks an occluded ray by setting tfar to -inf.
  return query.tfar == -kInfinity;
}

namespace {

// One packet of N ≤ 16 lanes, the first `count` valid.
template <int N, class Packet, class Trace>
void occluded_packet(RTCScene scene, const Ray* rays, int count, bool* occluded, Trace trace) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(64) int valid[N];
  alignas(64) Packet packet;
  for (int i = 0; i < N; ++i) {
    const Ray& r = rays[i < count ? i : 0];
    valid[i] = i < count ? -1 : 0;
    packet.org_x[i] = r.origin.x;
    packet.org_y[i] = r.origin.y;
    packet.org_z[i] = r.origin.z;
    packet.dir_x[i] = r.direction.x;
    packet.dir_y[i] = r.direction.y;
    packet.dir_z[i] = r.direction.z;
    packet.tnear[i] = r.tnear;
    packet.tfar[i] = r.tfar;
    packet.time[i] = 0.0f;
    packet.mask[i] = 0xFFFFFFFFu;
    packet.id[i] = 0;
    packet.flags[i] = 0;
  }
  trace(valid, scene, &context, &packet);
  for (int i = 0; i < count; ++i) occluded[i] = packet.tfar[i] == -kInfinity;
}

}  // namespace

void Bvh::occluded(const Ray* rays, int count, bool* occluded) const {
  // The narrowest packet that holds them: idle lanes cost as much as busy ones.
  if (count <= 4)
    occluded_packet<4, RTCRay4>(scene_, rays, count, occluded, rtcOccluded4);
  else if (count <= 8)
    occluded_packet<8, RTCRay8>(scene_, rays, count, occluded, rtcOccluded8);
  else
    occluded_packet<16, RTCRay16>(scene_, rays, count, occluded, rtcOccluded16);
}

}  // namespace duo::raytrace::embree
