#include "common/metrics/temporal.h"

#include <cmath>

#include "common/util/error.h"

namespace duo {

TemporalAccumulator::Frame TemporalAccumulator::frame_of(const Image& image) const {
  const std::size_t n = std::size_t(image.width()) * std::size_t(image.height());
  Frame f;
  f.luminance.resize(n);
  f.geometry.assign(n, 1);
  const int r = image.channel("R"), g = image.channel("G"), b = image.channel("B");
  const int id = image.find_channel("objectid");
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const std::size_t p = std::size_t(y) * std::size_t(image.width()) + std::size_t(x);
      f.luminance[p] = 0.2126f * image.at(x, y, r) + 0.7152f * image.at(x, y, g) + 0.0722f * image.at(x, y, b);
      if (id >= 0) f.geometry[p] = image.at(x, y, id) > 0.0f;
    }
  if (ao_) {
    const int ao = image.channel("ao");
    f.ao.resize(n);
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) f.ao[std::size_t(y) * std::size_t(image.width()) + std::size_t(x)] = image.at(x, y, ao);
  }
  for (const std::string& light : lights_) {
    const int v = image.channel("visibility." + light);
    std::vector<char>& lit = f.lit[light];
    lit.resize(n);
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        lit[std::size_t(y) * std::size_t(image.width()) + std::size_t(x)] = image.at(x, y, v) >= 0.5f;
  }
  return f;
}

void TemporalAccumulator::add(const Image& reference, const Image& test) {
  if (reference.width() != test.width() || reference.height() != test.height())
    throw InputError("the reference and test frames differ in size");
  if (!started_) {
    width_ = reference.width(), height_ = reference.height();
    for (const std::string& c : reference.channels())
      if (c.rfind("visibility.", 0) == 0 && test.has_channel(c)) lights_.push_back(c.substr(11));
    ao_ = reference.has_channel("ao") && test.has_channel("ao");
    if (ao_) ao_change_.assign(std::size_t(width_) * std::size_t(height_), 0.0);
    instability_.assign(std::size_t(width_) * std::size_t(height_), 0.0);
  } else if (reference.width() != width_ || reference.height() != height_) {
    throw InputError("a frame of " + std::to_string(reference.width()) + "x" + std::to_string(reference.height()) +
                     " in a sequence of " + std::to_string(width_) + "x" + std::to_string(height_));
  }
  Frame ref = frame_of(reference), tst = frame_of(test);
  if (started_) {
    for (std::size_t p = 0; p < instability_.size(); ++p)
      instability_[p] += std::abs(double(tst.luminance[p] - test_.luminance[p]) -
                                  double(ref.luminance[p] - reference_.luminance[p]));
    const auto seen = [&](std::size_t p) {
      return ref.geometry[p] && reference_.geometry[p] && tst.geometry[p] && test_.geometry[p];
    };
    if (ao_)
      for (std::size_t p = 0; p < instability_.size(); ++p) {
        if (!seen(p)) continue;
        ao_change_[p] += std::abs(double(tst.ao[p] - test_.ao[p]) - double(ref.ao[p] - reference_.ao[p]));
        ao_judged_ += 1.0;
      }
    for (const std::string& light : lights_) {
      Flips& f = flips_[light];
      const std::vector<char>&ra = reference_.lit[light], &rb = ref.lit[light], &ta = test_.lit[light],
                           &tb = tst.lit[light];
      for (std::size_t p = 0; p < instability_.size(); ++p) {
        if (!seen(p)) continue;
        f.judged += 1.0;
        f.flipped += ta[p] != tb[p] && ra[p] == rb[p];
        f.missed += ta[p] == tb[p] && ra[p] != rb[p];
      }
    }
    ++steps_;
  }
  reference_ = std::move(ref);
  test_ = std::move(tst);
  started_ = true;
}

TemporalResult TemporalAccumulator::result() const {
  TemporalResult r;
  r.steps = steps_;
  r.width = width_, r.height = height_;
  r.instability_map.resize(instability_.size(), 0.0f);
  double sum = 0.0;
  for (std::size_t p = 0; p < instability_.size(); ++p) {
    sum += instability_[p];
    if (steps_ > 0) r.instability_map[p] = float(instability_[p] / steps_);
  }
  if (steps_ > 0 && !instability_.empty()) r.instability = sum / (double(steps_) * double(instability_.size()));
  if (ao_) {
    double ao_sum = 0.0;
    r.ao_instability_map.resize(ao_change_.size(), 0.0f);
    for (std::size_t p = 0; p < ao_change_.size(); ++p) {
      ao_sum += ao_change_[p];
      if (steps_ > 0) r.ao_instability_map[p] = float(ao_change_[p] / steps_);
    }
    r.ao_instability = ao_judged_ > 0.0 ? ao_sum / ao_judged_ : 0.0;
  }
  for (const auto& [light, f] : flips_) {
    r.flip_rate[light] = f.judged > 0.0 ? f.flipped / f.judged : 0.0;
    r.missed_flip_rate[light] = f.judged > 0.0 ? f.missed / f.judged : 0.0;
  }
  return r;
}

}  // namespace duo
