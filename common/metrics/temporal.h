#pragma once
// Temporal artefacts over a reference and a test sequence of frames (the
// scene format's animation, render --frames), accumulated a frame pair at a
// time so a sequence of any length holds two frames in memory.
//
// A frame step pairs each pixel at frame t with a pixel at t − 1, in two ways:
//   on screen: the same pixel (what a viewer's eye at a fixed spot sees);
//   reprojected: where the surface point it shows at t was at t − 1, from
//     the reference's depth and the two frames' cameras (the images' scene
//     description), each value at t − 1 read bilinearly there (a shadow's
//     lit state is its interpolated visibility ≥ 0.5); a point that was
//     hidden, off screen or elsewhere (a moved object) at t − 1 is not
//     judged: the previous frame's depth, read there alike, must be the
//     point's distance from that camera to within 1 % (a depth edge or
//     another surface between the four pixels misses by far more). An
//     error fixed to the surfaces (a snapped cascade's jaggies, a bake) then
//     does not count as change when the camera moves; flicker and swimming do.
// Over the pixel steps judged (geometry in both sequences at both frames):
//   instability: the mean of |Δ test − Δ reference|, Δ the change of the
//     beauty's luminance (Rec. 709 weights, linear): change the reference
//     does not have, in radiance units; 0 when the test changes exactly as
//     the reference does (a static pair, an edge both follow).
//   ao_instability: the same of the `ao` channel (1 = unoccluded), when both
//     sequences have one: screen-space AO's flicker.
//   flip_rate (per light): the fraction whose test visibility crosses 0.5
//     (lit to shadowed or back) where the reference's does not: shadow-edge
//     shimmer and crawling acne.
//   missed_flip_rate (per light): the fraction whose reference visibility
//     crosses 0.5 where the test's does not: a shadow that fails to follow
//     what moves (a shadow baked once). Both rates are 0 exactly when every
//     pixel changes state with the reference.
// On screen, instability counts every pixel (the background too).
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/image/image.h"
#include "common/scene/camera.h"

namespace duo {

struct TemporalMeasures {
  double instability = 0.0;                        // radiance units (W/(m²·sr) of luminance)
  std::optional<double> ao_instability;            // AO units; absent unless both have `ao`
  std::map<std::string, double> flip_rate;         // by light name, in [0, 1]
  std::map<std::string, double> missed_flip_rate;  // by light name, in [0, 1]
  double judged = 0.0;  // the fraction of geometry pixel steps judged (reprojected: not disoccluded)
  std::vector<float> instability_map;     // per pixel, its mean over the steps, row 0 at the top
  std::vector<float> ao_instability_map;  // the same of `ao`; empty without ao_instability
};

struct TemporalResult {
  int steps = 0;  // frame pairs (t − 1, t) accumulated
  int width = 0, height = 0;
  TemporalMeasures on_screen;
  std::optional<TemporalMeasures> reprojected;  // absent unless both sequences carry depth and cameras
};

class TemporalAccumulator {
 public:
  // The next frame of both sequences. Throws InputError when a frame's size or
  // channels differ from the first's, or the beauty (R, G, B) is missing.
  void add(const Image& reference, const Image& test);
  TemporalResult result() const;

 private:
  struct Frame {
    std::vector<float> luminance;                  // per pixel
    std::vector<float> ao;                         // per pixel, when both sequences have `ao`
    std::vector<char> geometry;                    // objectid > 0, or all 1 without the channel
    std::vector<std::vector<float>> visibility;    // visibility.<light> per pixel, lights_ in order
    std::vector<float> depth;                      // the reference's: each pixel's distance along its ray (reprojection)
    std::vector<glm::vec3> position;               // the reference's: each pixel's world point (reprojection)
    Camera camera;                                 // the reference's (reprojection)
  };
  // Sums of one way of pairing pixels.
  struct Sums {
    std::vector<double> instability, ao;  // per pixel, summed over the steps
    double judged = 0, geometry = 0;      // pixel steps: judged, and showing geometry in both at t
    std::vector<std::array<double, 2>> flips;  // per light of lights_: flipped, missed
    void start(std::size_t pixels, bool with_ao, const std::vector<std::string>& lights);
    TemporalMeasures measures(int steps, std::size_t pixels, bool on_screen, const std::vector<std::string>& lights) const;
  };
  Frame frame_of(const Image& image, bool reference) const;
  // Where pixel p at t is read at t − 1: pixel `first` (−1: not judged), or
  // bilinearly between it, its right, lower and lower-right neighbours.
  struct Tap {
    long first = -1;
    float fx = 0.0f, fy = 0.0f;  // the weights of the right and lower neighbours
    double read(const std::vector<float>& v, std::size_t width) const;  // v there (first ≥ 0)
  };
  // Adds the step from the previous frames to (ref, tst) with pixel p at t read at previous[p].
  void accumulate(Sums& sums, const Frame& ref, const Frame& tst, const std::vector<Tap>& previous, bool on_screen);

  std::vector<std::string> lights_;  // in both sequences' first frames
  bool ao_ = false;                  // both sequences' first frames have `ao`
  bool reproject_ = false;           // both carry depth and a camera
  int width_ = 0, height_ = 0;
  bool started_ = false;
  Frame reference_, test_;  // the previous frame of each
  Sums on_screen_, reprojected_;
  int steps_ = 0;
};

}  // namespace duo
