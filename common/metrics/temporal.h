#pragma once
// Temporal artefacts over a reference and a test sequence of frames (the
// scene format's animation, render --frames), accumulated a frame pair at a
// time so a sequence of any length holds two frames in memory:
//
//   temporal.instability: the mean over pixels and frame steps of
//     |Δ_t test − Δ_t reference|, Δ_t the change of the beauty's luminance
//     (Rec. 709 weights, linear) from frame t − 1 to t: flicker and swimming
//     the reference does not have, in radiance units; 0 when the test changes
//     exactly as the reference does (a static pair, an edge both follow).
//   temporal.ao_instability: the same of the `ao` channel (1 = unoccluded),
//     when both sequences have one, over the pixels that show geometry in
//     both at t − 1 and t: screen-space AO's flicker at silhouettes.
//   shadow.<light>.flip_rate: over the frame steps and the pixels that show
//     geometry in both sequences at t − 1 and t, the fraction whose test
//     visibility crosses 0.5 (lit to shadowed or back) where the
//     reference's does not: shadow-edge shimmer and crawling acne.
//   shadow.<light>.missed_flip_rate: over the same pixel steps, the fraction
//     whose reference visibility crosses 0.5 where the test's does not: a
//     shadow that fails to follow what moves (a shadow baked once). Both
//     rates are 0 exactly when every pixel changes state with the reference.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/image/image.h"

namespace duo {

struct TemporalResult {
  int steps = 0;              // frame pairs (t − 1, t) accumulated
  double instability = 0.0;   // radiance units (W/(m²·sr) of luminance)
  std::optional<double> ao_instability;     // AO units; absent unless both have `ao`
  std::map<std::string, double> flip_rate;         // by light name, in [0, 1]
  std::map<std::string, double> missed_flip_rate;  // by light name, in [0, 1]
  int width = 0, height = 0;
  std::vector<float> instability_map;  // per pixel, its mean over the steps, row 0 at the top
  std::vector<float> ao_instability_map;  // the same of `ao` (0 off geometry); empty without ao_instability
};

class TemporalAccumulator {
 public:
  // The next frame of both sequences. Throws InputError when a frame's size or
  // channels differ from the first's, or the beauty (R, G, B) is missing.
  void add(const Image& reference, const Image& test);
  TemporalResult result() const;

 private:
  struct Frame {
    std::vector<float> luminance;                          // per pixel
    std::vector<float> ao;                                 // per pixel, when both sequences have `ao`
    std::vector<char> geometry;                            // objectid > 0, or all 1 without the channel
    std::map<std::string, std::vector<char>> lit;          // visibility.<light> ≥ 0.5, per pixel
  };
  Frame frame_of(const Image& image) const;

  std::vector<std::string> lights_;  // in both sequences' first frames
  bool ao_ = false;                  // both sequences' first frames have `ao`
  int width_ = 0, height_ = 0;
  bool started_ = false;
  Frame reference_, test_;            // the previous frame of each
  std::vector<double> instability_;   // per pixel, summed over the steps
  struct Flips {
    double flipped = 0, missed = 0, judged = 0;  // pixel steps
  };
  std::map<std::string, Flips> flips_;      // by light
  std::vector<double> ao_change_;           // per pixel, Σ |Δ test − Δ reference| of ao over its judged steps
  double ao_judged_ = 0;                    // judged pixel steps of ao
  int steps_ = 0;
};

}  // namespace duo
