#pragma once
// compare.json of two frame sequences (compare --frames, the suite's sequence
// jobs), a frame pair at a time:
//   "frames"       each pair's comparison_json, with its "frame" number (its
//                  definitions once, at the top)
//   "mean"         the mean over the frames of every number all frames have
//                  (mean.beauty.flip, mean.shadow.sun.visibility_rmse, …)
//   "temporal"     instability, ao_instability (when both have `ao`), steps,
//                  and "reprojected": instability, ao_instability, judged
//   "shadow"       <light>.flip_rate, missed_flip_rate, reprojected_flip_rate,
//                  reprojected_missed_flip_rate
//   "definitions"  the frames' and the temporal metrics' (common/metrics/temporal.h)
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/image/image.h"
#include "common/metrics/comparison.h"
#include "common/metrics/temporal.h"

namespace duo {

// The temporal metrics' definitions, for compare.json and the report.
const std::vector<std::pair<std::string, std::string>>& temporal_definitions();

// An instability map (TemporalMeasures::instability_map, …) as a PNG: magma
// from 0 (black) to the map's largest value (pale yellow).
std::vector<std::uint8_t> instability_png(const std::vector<float>& map, int width, int height);
// That largest value, at least 1e-6 (a map of zeros stays black).
float instability_scale(const std::vector<float>& map);

class SequenceComparison {
 public:
  // The next frame pair and its comparison; returns that frame's JSON. Throws
  // InputError when the pair's size or channels differ from the first's.
  const nlohmann::json& add(int frame, const Comparison& c, const Image& reference, const Image& test);
  int frames() const { return int(frames_.size()); }
  nlohmann::json json() const;
  TemporalResult temporal() const { return temporal_.result(); }

 private:
  TemporalAccumulator temporal_;
  nlohmann::json frames_ = nlohmann::json::array();
  nlohmann::json definitions_;
};

}  // namespace duo
