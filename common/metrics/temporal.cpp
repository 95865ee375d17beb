#include "common/metrics/temporal.h"

#include <cmath>

#include "common/render/scene_description.h"
#include "common/util/error.h"

namespace duo {
namespace {

// The previous frame's bilinear depth must match the point's distance to this
// relative tolerance: far above the interpolation error of a surface's depth
// over one pixel, far below a jump between surfaces.
constexpr float kDepthTolerance = 0.01f;

// Channel c of every pixel, row 0 at the top.
std::vector<float> plane(const Image& image, int c) {
  std::vector<float> out(std::size_t(image.width()) * std::size_t(image.height()));
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) out[std::size_t(y) * std::size_t(image.width()) + std::size_t(x)] = image.at(x, y, c);
  return out;
}

}  // namespace

double TemporalAccumulator::Tap::read(const std::vector<float>& v, std::size_t width) const {
  const auto q = std::size_t(first);
  if (fx == 0.0f && fy == 0.0f) return double(v[q]);
  const double top = (1.0 - fx) * v[q] + fx * v[q + 1];
  const double bottom = (1.0 - fx) * v[q + width] + fx * v[q + width + 1];
  return (1.0 - fy) * top + fy * bottom;
}

TemporalAccumulator::Frame TemporalAccumulator::frame_of(const Image& image, bool reference) const {
  const std::size_t n = std::size_t(image.width()) * std::size_t(image.height());
  Frame f;
  const std::vector<float> r = plane(image, image.channel("R")), g = plane(image, image.channel("G")),
                           b = plane(image, image.channel("B"));
  f.luminance.resize(n);
  for (std::size_t p = 0; p < n; ++p) f.luminance[p] = 0.2126f * r[p] + 0.7152f * g[p] + 0.0722f * b[p];
  f.geometry.assign(n, 1);
  if (const int id = image.find_channel("objectid"); id >= 0) {
    const std::vector<float> ids = plane(image, id);
    for (std::size_t p = 0; p < n; ++p) f.geometry[p] = ids[p] > 0.0f;
  }
  if (ao_) f.ao = plane(image, image.channel("ao"));
  for (const std::string& light : lights_) f.visibility.push_back(plane(image, image.channel("visibility." + light)));
  if (reference && reproject_) {
    f.camera = read_scene_description(image)->camera;
    f.depth = plane(image, image.channel("depth"));
    const PrimaryRays rays(f.camera);
    f.position.resize(n);
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const std::size_t p = std::size_t(y) * std::size_t(image.width()) + std::size_t(x);
        f.position[p] = f.camera.position + f.depth[p] * rays.direction(float(x) + 0.5f, float(y) + 0.5f);
      }
  }
  return f;
}

void TemporalAccumulator::Sums::start(std::size_t pixels, bool with_ao, const std::vector<std::string>& lights) {
  instability.assign(pixels, 0.0);
  if (with_ao) ao.assign(pixels, 0.0);
  flips.assign(lights.size(), {0.0, 0.0});
}

void TemporalAccumulator::accumulate(Sums& s, const Frame& ref, const Frame& tst, const std::vector<Tap>& previous,
                                     bool on_screen) {
  const auto w = std::size_t(width_);
  for (std::size_t p = 0; p < previous.size(); ++p) {
    const bool geometry = ref.geometry[p] && tst.geometry[p];
    s.geometry += geometry;
    const Tap& tap = previous[p];
    if (tap.first < 0) continue;
    const auto q = std::size_t(tap.first);
    const auto at = [&](const std::vector<float>& v) { return tap.read(v, w); };  // the previous frame where p was
    const double change = std::abs((tst.luminance[p] - at(test_.luminance)) - (ref.luminance[p] - at(reference_.luminance)));
    const bool judged = geometry && reference_.geometry[q] && test_.geometry[q];
    if (on_screen || judged) s.instability[p] += change;  // on screen: every pixel, the background too
    if (!judged) continue;
    s.judged += 1.0;
    if (ao_) s.ao[p] += std::abs((tst.ao[p] - at(test_.ao)) - (ref.ao[p] - at(reference_.ao)));
    for (std::size_t i = 0; i < lights_.size(); ++i) {
      const bool test_flips = (at(test_.visibility[i]) >= 0.5) != (tst.visibility[i][p] >= 0.5f);
      const bool reference_flips = (at(reference_.visibility[i]) >= 0.5) != (ref.visibility[i][p] >= 0.5f);
      std::array<double, 2>& f = s.flips[i];
      f[0] += test_flips && !reference_flips;
      f[1] += reference_flips && !test_flips;
    }
  }
}

void TemporalAccumulator::add(const Image& reference, const Image& test) {
  if (reference.width() != test.width() || reference.height() != test.height())
    throw InputError("the reference and test frames differ in size");
  const std::size_t n = std::size_t(reference.width()) * std::size_t(reference.height());
  if (!started_) {
    width_ = reference.width(), height_ = reference.height();
    for (const std::string& c : reference.channels())
      if (c.rfind("visibility.", 0) == 0 && test.has_channel(c)) lights_.push_back(c.substr(11));
    ao_ = reference.has_channel("ao") && test.has_channel("ao");
    const std::optional<SceneDescription> scene = read_scene_description(reference);
    reproject_ = reference.has_channel("depth") && scene && scene->camera.width == width_ &&
                 scene->camera.height == height_;
    on_screen_.start(n, ao_, lights_);
    if (reproject_) reprojected_.start(n, ao_, lights_);
  } else if (reference.width() != width_ || reference.height() != height_) {
    throw InputError("a frame of " + std::to_string(reference.width()) + "x" + std::to_string(reference.height()) +
                     " in a sequence of " + std::to_string(width_) + "x" + std::to_string(height_));
  }
  Frame ref = frame_of(reference, true), tst = frame_of(test, false);
  if (started_) {
    std::vector<Tap> same(n);
    for (std::size_t p = 0; p < n; ++p) same[p].first = long(p);
    accumulate(on_screen_, ref, tst, same, true);
    if (reproject_) {
      std::vector<Tap> previous(n);
      const auto w = std::size_t(width_);
      for (std::size_t p = 0; p < n; ++p) {
        if (!ref.geometry[p]) continue;
        const std::optional<glm::vec2> film = film_position(reference_.camera, ref.position[p]);
        if (!film) continue;
        // The four pixel centres around the film position, all inside and all this surface point's.
        const glm::vec2 corner = *film - 0.5f;
        if (!(corner.x >= 0.0f && corner.y >= 0.0f && corner.x < float(width_ - 1) && corner.y < float(height_ - 1))) continue;
        const std::size_t q = std::size_t(corner.y) * w + std::size_t(corner.x);
        const Tap tap{long(q), corner.x - std::floor(corner.x), corner.y - std::floor(corner.y)};
        bool seen = true;
        for (const std::size_t k : {q, q + 1, q + w, q + w + 1}) seen = seen && reference_.geometry[k] && test_.geometry[k];
        if (!seen) continue;
        const double expected = glm::length(ref.position[p] - reference_.camera.position);
        if (std::abs(tap.read(reference_.depth, w) - expected) <= kDepthTolerance * expected) previous[p] = tap;
      }
      accumulate(reprojected_, ref, tst, previous, false);
    }
    ++steps_;
  }
  reference_ = std::move(ref);
  test_ = std::move(tst);
  started_ = true;
}

TemporalMeasures TemporalAccumulator::Sums::measures(int steps, std::size_t pixels, bool on_screen,
                                                     const std::vector<std::string>& lights) const {
  TemporalMeasures m;
  m.judged = geometry > 0.0 ? judged / geometry : 0.0;
  const auto mean_map = [&](const std::vector<double>& sums, std::vector<float>& map) {
    map.resize(sums.size(), 0.0f);
    double total = 0.0;
    for (std::size_t p = 0; p < sums.size(); ++p) {
      total += sums[p];
      if (steps > 0) map[p] = float(sums[p] / steps);
    }
    return total;
  };
  const double change = mean_map(this->instability, m.instability_map);
  const double over = on_screen ? double(steps) * double(pixels) : judged;
  m.instability = over > 0.0 ? change / over : 0.0;
  if (!ao.empty()) {
    const double sum = mean_map(ao, m.ao_instability_map);
    m.ao_instability = judged > 0.0 ? sum / judged : 0.0;
  }
  for (std::size_t i = 0; i < lights.size(); ++i) {
    m.flip_rate[lights[i]] = judged > 0.0 ? flips[i][0] / judged : 0.0;
    m.missed_flip_rate[lights[i]] = judged > 0.0 ? flips[i][1] / judged : 0.0;
  }
  return m;
}

TemporalResult TemporalAccumulator::result() const {
  TemporalResult r;
  r.steps = steps_;
  r.width = width_, r.height = height_;
  const std::size_t n = std::size_t(width_) * std::size_t(height_);
  r.on_screen = on_screen_.measures(steps_, n, true, lights_);
  if (reproject_) r.reprojected = reprojected_.measures(steps_, n, false, lights_);
  return r;
}

}  // namespace duo
