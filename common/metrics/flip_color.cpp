// FLIP's colour pipeline (Andersson et al., HPG 2020): the images are
// filtered by contrast sensitivity functions in YCxCz, taken back to CIELAB, and
// their Hunt-adjusted HyAB distance is compressed and remapped to [0, 1].
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "common/metrics/flip_pipeline.h"

namespace duo::flip {
namespace {

using Vec3 = std::array<float, 3>;

constexpr double kPi = 3.14159265358979323846;
constexpr Vec3 kWhiteD65 = {0.950428545f, 1.0f, 1.088900371f};  // XYZ of linear RGB (1, 1, 1)

// Linear sRGB (D65) ↔ CIE XYZ, the matrices of the reference implementation.
Vec3 xyz_from_linear_rgb(Vec3 c) {
  return {0.412386563f * c[0] + 0.357591491f * c[1] + 0.180450491f * c[2],
          0.212636822f * c[0] + 0.715182982f * c[1] + 0.072180196f * c[2],
          0.019330620f * c[0] + 0.119197164f * c[1] + 0.950372587f * c[2]};
}
Vec3 linear_rgb_from_xyz(Vec3 c) {
  return {3.241003275f * c[0] - 1.537398934f * c[1] - 0.498615861f * c[2],
          -0.969224334f * c[0] + 1.875930071f * c[1] + 0.041554224f * c[2],
          0.055639423f * c[0] - 0.204011202f * c[1] + 1.057148933f * c[2]};
}

// Cube root of a positive, finite t: a first guess from the float's bits (its
// exponent divided by 3), then two Halley steps, each cubing the relative error
// (3e-2 → 1e-5 → float rounding). A quarter of LDR-FLIP's time went to std::cbrt.
float cube_root(float t) {
  float y = std::bit_cast<float>(std::bit_cast<std::uint32_t>(t) / 3u + 709921077u);
  for (int i = 0; i < 2; ++i) {
    const float y3 = y * y * y;
    y *= (y3 + 2.0f * t) / (2.0f * y3 + t);
  }
  return y;
}

// CIELAB's compressive function of a white-relative tristimulus value.
float lab_f(float t) {
  constexpr float delta = 6.0f / 29.0f;
  return t > delta * delta * delta ? cube_root(t) : t / (3.0f * delta * delta) + 4.0f / 29.0f;
}

// CIELAB with the Hunt effect: chroma scales with lightness, a*·L*/100, b*·L*/100.
Vec3 hunt_lab_from_linear_rgb(Vec3 rgb) {
  const Vec3 xyz = xyz_from_linear_rgb(rgb);
  const float fx = lab_f(xyz[0] / kWhiteD65[0]), fy = lab_f(xyz[1]), fz = lab_f(xyz[2] / kWhiteD65[2]);
  const float l = 116.0f * fy - 16.0f;
  return {l, 0.01f * l * 500.0f * (fx - fy), 0.01f * l * 200.0f * (fy - fz)};
}

// HyAB: city-block distance in lightness plus Euclidean distance in (a, b).
float hyab(Vec3 p, Vec3 q) {
  const float da = p[1] - q[1], db = p[2] - q[2];
  return std::fabs(p[0] - q[0]) + std::sqrt(da * da + db * db);
}

// FLIP's colour-difference constants: exponent qc, and the remap's knee: errors up
// to pc·cmax map linearly onto [0, pt], the rest onto (pt, 1].
constexpr float kQc = 0.7f, kPc = 0.4f, kPt = 0.95f;

// The largest colour difference, green vs blue, raised to qc.
float max_color_distance() {
  return std::pow(hyab(hunt_lab_from_linear_rgb({0, 1, 0}), hunt_lab_from_linear_rgb({0, 0, 1})), kQc);
}

// Contrast sensitivity functions, one a channel, as sums of Gaussians in the
// frequency domain; spatially a·sqrt(π/b)·exp(−π²x²/b), x in degrees, with the
// paper's (a, b) per channel. Cz's is a sum of two Gaussians, so it is separated
// as two 1-D filters whose 2-D products are added (the reference's
// misc/separatedConvolutions.pdf).
struct SpatialFilters {
  std::vector<float> y, cx, cz1, cz2;
};

SpatialFilters spatial_filters(double ppd) {
  constexpr double b_y = 0.0047, b_cx = 0.0053;                               // achromatic, red-green (a = 1)
  constexpr double a_cz1 = 34.1, b_cz1 = 0.04, a_cz2 = 13.5, b_cz2 = 0.025;  // blue-yellow
  // Radius: three standard deviations, sqrt(b / 2π²) degrees, of the widest Gaussian.
  const int radius = int(std::ceil(3.0 * std::sqrt(b_cz1 / (2.0 * kPi * kPi)) * ppd));
  auto profile = [&](double b, int i) { return std::exp(-kPi * kPi * (i / ppd) * (i / ppd) / b); };
  // Each Cz factor carries the square root of its Gaussian's a·sqrt(π/b), so the
  // outer product of a factor with itself is that Gaussian; Y's and Cx's constants
  // cancel in the normalisation.
  const double k1 = std::sqrt(a_cz1 * std::sqrt(kPi / b_cz1)), k2 = std::sqrt(a_cz2 * std::sqrt(kPi / b_cz2));
  std::vector<double> y, cx, cz1, cz2;
  double sy = 0, scx = 0, scz1 = 0, scz2 = 0;
  for (int i = -radius; i <= radius; ++i) {
    sy += y.emplace_back(profile(b_y, i));
    scx += cx.emplace_back(profile(b_cx, i));
    scz1 += cz1.emplace_back(k1 * profile(b_cz1, i));
    scz2 += cz2.emplace_back(k2 * profile(b_cz2, i));
  }
  // Normalise each 2-D filter to sum 1; Cz's 2-D sum is scz1² + scz2².
  const double ncz = 1.0 / std::sqrt(scz1 * scz1 + scz2 * scz2);
  SpatialFilters f;
  for (std::size_t i = 0; i < y.size(); ++i) {
    f.y.push_back(float(y[i] / sy));
    f.cx.push_back(float(cx[i] / scx));
    f.cz1.push_back(float(cz1[i] * ncz));
    f.cz2.push_back(float(cz2[i] * ncz));
  }
  return f;
}

}  // namespace

void opponent_from_image(const Image& image, const ToneStage& tone, Opponent& o) {
  o.width = image.width();
  o.height = image.height();
  const std::size_t n = std::size_t(o.width) * std::size_t(o.height);
  o.y.resize(n), o.cx.resize(n), o.cz.resize(n);
  const int channels = image.channel_count();
  const int r = image.channel("R"), g = image.channel("G"), b = image.channel("B");
  const float* const pixels = image.data().data();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& s) {
    for (std::size_t i = s.begin(); i < s.end(); ++i) {
      const float* p = pixels + i * std::size_t(channels);
      Vec3 c = {p[r] * tone.scale, p[g] * tone.scale, p[b] * tone.scale};
      if (tone.curve == ToneStage::Curve::reinhard) {
        const float k = 1.0f / (1.0f + 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2]);
        for (float& v : c) v *= k;
      } else if (tone.curve == ToneStage::Curve::rational) {
        for (float& v : c) v = (tone.a * v * v + tone.b * v + tone.c0) / (tone.d * v * v + tone.e * v + tone.f);
      }
      for (float& v : c) v = std::clamp(v, 0.0f, 1.0f);
      const Vec3 xyz = xyz_from_linear_rgb(c);
      const float x = xyz[0] / kWhiteD65[0], y = xyz[1], z = xyz[2] / kWhiteD65[2];
      o.y[i] = 116.0f * y - 16.0f;
      o.cx[i] = 500.0f * (x - y);
      o.cz[i] = 200.0f * (y - z);
    }
  });
}

void color_difference(Workspace& ws, double ppd) {
  const Opponent &ref = ws.reference, &test = ws.test;
  const int w = ref.width, h = ref.height;
  const std::size_t n = std::size_t(w) * h;
  const SpatialFilters f = spatial_filters(ppd);
  const std::size_t taps = f.y.size();

  // 1. Spatial filter, horizontal pass.
  for (Plane& plane : ws.filtered) plane.resize(n);
  ColorPlanes fr{ws.filtered[0], ws.filtered[1], ws.filtered[2], ws.filtered[3]};
  ColorPlanes ft{ws.filtered[4], ws.filtered[5], ws.filtered[6], ws.filtered[7]};
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    std::vector<float> pad(w + taps - 1);
    for (int y = rows.begin(); y < rows.end(); ++y) {
      const std::size_t o = std::size_t(y) * w;
      for (auto [src, dst] : {std::pair{&ref, &fr}, std::pair{&test, &ft}}) {
        convolve_row(src->y.data() + o, dst->y.data() + o, w, f.y, pad.data());
        convolve_row(src->cx.data() + o, dst->cx.data() + o, w, f.cx, pad.data());
        convolve_row(src->cz.data() + o, dst->cz1.data() + o, w, f.cz1, pad.data());
        convolve_row(src->cz.data() + o, dst->cz2.data() + o, w, f.cz2, pad.data());
      }
    }
  });

  // 2. Vertical pass, then each pixel's colour difference.
  const float cmax = max_color_distance(), pccmax = kPc * cmax;
  Plane& out = ws.color;
  out.resize(n);
  vertical_pass(
      w, h,
      [&](int y, float* const* col) {
        int i = 0;
        for (const ColorPlanes* src : {&fr, &ft}) {
          convolve_column(src->y.data(), w, h, y, f.y, col[i++]);
          convolve_column(src->cx.data(), w, h, y, f.cx, col[i++]);
          convolve_column(src->cz1.data(), w, h, y, f.cz1, col[i++]);
          convolve_column(src->cz2.data(), w, h, y, f.cz2, col[i++]);
        }
      },
      [&](int y, int x, const float* const* col) {
        // 3. Filtered YCxCz → linear RGB clamped to [0, 1] → Hunt-adjusted CIELAB.
        auto lab = [&](int c) {
          const float yy = (col[c][x] + 16.0f) / 116.0f;
          const Vec3 xyz = {(yy + col[c + 1][x] / 500.0f) * kWhiteD65[0], yy,
                            (yy - (col[c + 2][x] + col[c + 3][x]) / 200.0f) * kWhiteD65[2]};
          Vec3 rgb = linear_rgb_from_xyz(xyz);
          for (float& v : rgb) v = std::clamp(v, 0.0f, 1.0f);
          return hunt_lab_from_linear_rgb(rgb);
        };
        // 4. HyAB distance, compressed by ^qc, remapped to [0, 1] with a knee at pc·cmax.
        const float d = std::pow(hyab(lab(0), lab(4)), kQc);
        out[std::size_t(y) * w + x] =
            d < pccmax ? d * kPt / pccmax : kPt + (d - pccmax) / (cmax - pccmax) * (1.0f - kPt);
      });
}

}  // namespace duo::flip
