#pragma once
// The setting both backends read for supersampling: [aa], strata per pixel
// side. Pixel (x, y) is sampled at the centres of a k × k ordered grid,
// film position (x + (sx + ½)/k, y + (sy + ½)/k), and box-filtered; each
// backend's file says how it renders that grid. The object id of a pixel is
// not averaged but voted for (ObjectIdVote).
#include <array>

#include "common/util/setting_spec.h"
#include "common/util/settings.h"

namespace duo {

// Reads [aa] (default 1). Read as a number so 2.5 is rejected rather than
// truncated; throws InputError unless it is an integer from 1 to 64.
int read_supersampling(Settings& settings);
SettingSpec supersampling_setting();  // [aa]

// The object id a pixel's samples vote for: the id the most samples see, ties
// going to the id seen first (samples are added in stratum order: rows from
// the top, each left to right). It tallies the first kMaxIds distinct ids; a
// later new id is not counted (a pixel that sees more objects than that is
// noise either way). The rasterizer's resolve (raster/shaders/resolve_fs.glsl)
// votes the same way, so equal samples give equal ids.
class ObjectIdVote {
 public:
  static constexpr int kMaxIds = 8;
  void add(float id) {
    for (int i = 0; i < distinct_; ++i)
      if (ids_[std::size_t(i)] == id) {
        ++counts_[std::size_t(i)];
        return;
      }
    if (distinct_ == kMaxIds) return;
    ids_[std::size_t(distinct_)] = id;
    counts_[std::size_t(distinct_++)] = 1;
  }
  float winner() const {  // 0 (background) when nothing was added
    int best = 0;
    for (int i = 1; i < distinct_; ++i)
      if (counts_[std::size_t(i)] > counts_[std::size_t(best)]) best = i;
    return distinct_ ? ids_[std::size_t(best)] : 0.0f;
  }

 private:
  std::array<float, kMaxIds> ids_{};
  std::array<int, kMaxIds> counts_{};
  int distinct_ = 0;
};

}  // namespace duo
