#include "common/report/sequence_comparison.h"

#include <algorithm>

#include "common/report/colormap.h"
#include "common/report/comparison_report.h"
#include "common/report/png_codec.h"

namespace duo {
namespace {

using Json = nlohmann::json;

// The numbers of `first` that every frame has, averaged; the images'
// metadata and sizes are no measurements and are left out.
Json mean_of(const Json& frames, const Json& first, const std::vector<std::string>& path) {
  Json out = Json::object();
  for (const auto& [key, value] : first.items()) {
    if (path.empty() && (key == "reference" || key == "test" || key == "frame" || key == "width" || key == "height"))
      continue;
    std::vector<std::string> at = path;
    at.push_back(key);
    if (value.is_object()) {
      Json inner = mean_of(frames, value, at);
      if (!inner.empty()) out[key] = std::move(inner);
      continue;
    }
    if (!value.is_number()) continue;
    double sum = 0.0;
    bool everywhere = true;
    for (const Json& frame : frames) {
      const Json* v = &frame;
      for (const std::string& k : at) {
        if (!v->is_object() || !v->contains(k)) { v = nullptr; break; }
        v = &(*v)[k];
      }
      if (!v || !v->is_number()) { everywhere = false; break; }
      sum += v->get<double>();
    }
    if (everywhere) out[key] = sum / double(frames.size());
  }
  return out;
}

}  // namespace

float instability_scale(const std::vector<float>& map) {
  float most = 1e-6f;
  for (float v : map) most = std::max(most, v);
  return most;
}

std::vector<std::uint8_t> instability_png(const std::vector<float>& map, int width, int height) {
  return encode_png(magma_image(map, width, height, instability_scale(map)));
}

const std::vector<std::pair<std::string, std::string>>& temporal_definitions() {
  static const std::vector<std::pair<std::string, std::string>> d = {
      {"temporal.instability", "the mean over pixels and frame steps of |Δ test − Δ reference|, Δ the change of the "
                               "beauty's luminance (Rec. 709) from one frame to the next: flicker and swimming the "
                               "reference does not have"},
      {"temporal.ao_instability", "the same of the ao channel, over pixels that show geometry in both sequences at "
                                  "both frames of a step"},
      {"shadow.*.flip_rate", "the fraction of pixel steps (geometry in both, at both frames) whose test visibility "
                             "crosses 0.5 where the reference's does not"},
      {"shadow.*.missed_flip_rate", "the fraction of the same pixel steps whose reference visibility crosses 0.5 "
                                    "where the test's does not: a shadow that does not follow what moves"},
      {"temporal.reprojected", "the same measures with each pixel paired with where its surface point was in the "
                               "previous frame (the reference's depth and the frames' cameras; hidden, off-screen "
                               "and moved points not judged; judged: the fraction of geometry pixel steps that are): "
                               "an error fixed to the surfaces does not count as change when the camera moves"},
      {"shadow.*.reprojected_flip_rate", "flip_rate over the reprojected pixel steps"},
      {"shadow.*.reprojected_missed_flip_rate", "missed_flip_rate over the reprojected pixel steps"},
      {"mean", "each frame's number, averaged over the frames"},
  };
  return d;
}

const Json& SequenceComparison::add(int frame, const Comparison& c, const Image& reference, const Image& test) {
  temporal_.add(reference, test);
  Json j = comparison_json(c, reference, test);
  if (j.contains("definitions")) {
    definitions_ = j["definitions"];
    j.erase("definitions");
  }
  j["frame"] = frame;
  frames_.push_back(std::move(j));
  return frames_.back();
}

Json SequenceComparison::json() const {
  Json j = {{"frames", frames_}};
  if (!frames_.empty()) j["mean"] = mean_of(frames_, frames_[0], {});
  const TemporalResult t = temporal_.result();
  const TemporalMeasures& screen = t.on_screen;
  j["temporal"] = {{"instability", screen.instability}, {"steps", t.steps}};
  if (screen.ao_instability) j["temporal"]["ao_instability"] = *screen.ao_instability;
  for (const auto& [light, rate] : screen.flip_rate) {
    j["shadow"][light]["flip_rate"] = rate;
    j["shadow"][light]["missed_flip_rate"] = screen.missed_flip_rate.at(light);
  }
  if (const std::optional<TemporalMeasures>& moved = t.reprojected) {
    Json reprojected = {{"instability", moved->instability}, {"judged", moved->judged}};
    if (moved->ao_instability) reprojected["ao_instability"] = *moved->ao_instability;
    j["temporal"]["reprojected"] = std::move(reprojected);
    for (const auto& [light, rate] : moved->flip_rate) {
      j["shadow"][light]["reprojected_flip_rate"] = rate;
      j["shadow"][light]["reprojected_missed_flip_rate"] = moved->missed_flip_rate.at(light);
    }
  }
  Json definitions = definitions_.is_object() ? definitions_ : Json::object();
  for (const auto& [key, text] : temporal_definitions()) definitions[key] = text;
  j["definitions"] = definitions;
  return j;
}

}  // namespace duo
