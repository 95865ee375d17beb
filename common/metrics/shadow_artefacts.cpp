#include "common/metrics/shadow_artefacts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/render/channels.h"
#include "common/metrics/distance_transform.h"
#include "common/shading/shading.h"

namespace duo {
namespace {

// Boundary pixels of a thresholded visibility over the analysed pixels.
std::vector<std::uint8_t> boundary(const std::vector<std::uint8_t>& lit, const std::vector<std::uint8_t>& analysed,
                                   int w, int h) {
  std::vector<std::uint8_t> b(lit.size(), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      if (!analysed[i]) continue;
      auto differs = [&](int nx, int ny) {
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) return false;
        const std::size_t j = std::size_t(ny) * w + nx;
        return analysed[j] && lit[j] != lit[i];
      };
      b[i] = differs(x - 1, y) || differs(x + 1, y) || differs(x, y - 1) || differs(x, y + 1);
    }
  return b;
}

// Fills rates of bins from per-bin counts.
void finish(std::vector<ArtefactBin>& bins, const std::vector<std::size_t>& acne, const std::vector<std::size_t>& leak) {
  for (std::size_t k = 0; k < bins.size(); ++k)
    if (bins[k].pixels) {
      bins[k].acne_rate = double(acne[k]) / double(bins[k].pixels);
      bins[k].leak_rate = double(leak[k]) / double(bins[k].pixels);
    }
}

// One 3×3 erosion (keep = false: a pixel stays set only if its analysed
// 8-neighbours are) or dilation (a pixel becomes set if any analysed
// 8-neighbour is) of `set` over the analysed pixels.
std::vector<std::uint8_t> morph(const std::vector<std::uint8_t>& set, const std::vector<std::uint8_t>& analysed, int w,
                                int h, bool dilate) {
  std::vector<std::uint8_t> out(set);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      if (!analysed[i]) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int u = x + dx, v = y + dy;
          if (u < 0 || v < 0 || u >= w || v >= h) continue;
          const std::size_t j = std::size_t(v) * w + u;
          if (!analysed[j]) continue;
          if (dilate && set[j]) out[i] = 1;
          if (!dilate && !set[j]) out[i] = 0;
        }
    }
  return out;
}

// The lit mask without features under 3 px: an opening (removes lit specks
// and slivers) then a closing (removes shadowed ones), 3×3.
std::vector<std::uint8_t> cleaned(const std::vector<std::uint8_t>& lit, const std::vector<std::uint8_t>& analysed, int w,
                                  int h) {
  const auto opened = morph(morph(lit, analysed, w, h, false), analysed, w, h, true);
  return morph(morph(opened, analysed, w, h, true), analysed, w, h, false);
}

// The nearest-rank percentile q of sorted values (q in (0, 1]).
double percentile(const std::vector<float>& sorted, double q) {
  const auto rank = std::size_t(std::ceil(q * double(sorted.size())));
  return sorted[std::max<std::size_t>(rank, 1) - 1];
}

ShadowArtefacts analyse_light(const Image& ref, const Image& test, const PixelMask& mask, const SceneDescription& scene,
                              const Light& light) {
  const int w = ref.width(), h = ref.height();
  const std::string vis = channels::visibility(light.name);
  const int vr = ref.channel(vis), vt = test.channel(vis), depth = ref.channel(channels::depth);
  const int nx = ref.channel(channels::normal[0]), ny = ref.channel(channels::normal[1]), nz = ref.channel(channels::normal[2]);
  const PrimaryRays rays(scene.camera);
  const shading::LightParams params = shading::light_params(light);

  ShadowArtefacts a;
  a.light = light.name;
  const std::size_t n = std::size_t(w) * h;
  std::vector<std::uint8_t> analysed(n, 0), lit_ref(n, 0), lit_test(n, 0);
  std::vector<float> ndotl(n, 0.0f), v_ref(n, 0.0f), v_test(n, 0.0f);
  a.classes.assign(n, 0);
  double squared = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      if (!mask.empty() && !mask[i]) continue;
      const glm::vec3 nrm(ref.at(x, y, nx), ref.at(x, y, ny), ref.at(x, y, nz));
      const glm::vec3 p = scene.camera.position + ref.at(x, y, depth) * rays.direction(x + 0.5f, y + 0.5f);
      const shading::LightSample s = shading::sample_light(params, p);
      if (!shading::light_reaches(nrm, s)) continue;
      analysed[i] = 1;
      ndotl[i] = glm::dot(nrm, s.wi);
      v_ref[i] = ref.at(x, y, vr);
      v_test[i] = test.at(x, y, vt);
      lit_ref[i] = v_ref[i] >= 0.5f;
      lit_test[i] = v_test[i] >= 0.5f;
      squared += double(v_test[i] - v_ref[i]) * double(v_test[i] - v_ref[i]);
      ++a.facing_pixels;
    }
  if (a.facing_pixels) a.visibility_rmse = std::sqrt(squared / double(a.facing_pixels));

  // Boundaries and their distance: directed distances both ways. The raw
  // boundaries give the mean and Hausdorff distance (and the edge band). The
  // percentiles are taken over the shadow edges, the boundaries of the masks
  // cleaned of features under 3 px, each measured to the other image's raw
  // boundary: a speckle or a thin row of acne or leak (acne_rate's and
  // leak_rate's business) has no edge pixels of its own, and as a raw
  // boundary it can only shorten the other image's distances. A cleaned edge
  // lies within 2 px of its own raw boundary, so p95 ≤ Hausdorff + 2.
  const std::vector<std::uint8_t> b_ref = boundary(lit_ref, analysed, w, h), b_test = boundary(lit_test, analysed, w, h);
  const std::vector<float> to_ref = distance_transform(b_ref, w, h), to_test = distance_transform(b_test, w, h);
  const bool has_ref = std::count(b_ref.begin(), b_ref.end(), 1) > 0, has_test = std::count(b_test.begin(), b_test.end(), 1) > 0;
  // Every boundary pixel's distance to the other image's boundary, sorted.
  const auto directed = [n](const std::vector<std::uint8_t>& b1, const std::vector<float>& to2,
                            const std::vector<std::uint8_t>& b2, const std::vector<float>& to1) {
    std::vector<float> d;
    for (std::size_t i = 0; i < n; ++i) {
      if (b1[i]) d.push_back(to2[i]);
      if (b2[i]) d.push_back(to1[i]);
    }
    std::sort(d.begin(), d.end());
    return d;
  };
  if (has_ref && has_test) {
    const std::vector<float> distances = directed(b_test, to_ref, b_ref, to_test);
    double sum = 0.0;
    for (float d : distances) sum += d;
    a.boundary_mean_px = sum / double(distances.size());
    a.boundary_hausdorff_px = distances.back();
  } else if (!has_ref && !has_test) {
    a.boundary_mean_px = a.boundary_hausdorff_px = 0.0;
  }
  const std::vector<std::uint8_t> e_ref = boundary(cleaned(lit_ref, analysed, w, h), analysed, w, h),
                                  e_test = boundary(cleaned(lit_test, analysed, w, h), analysed, w, h);
  const bool edges_ref = std::count(e_ref.begin(), e_ref.end(), 1) > 0, edges_test = std::count(e_test.begin(), e_test.end(), 1) > 0;
  if (edges_ref && edges_test && has_ref && has_test) {
    const std::vector<float> distances = directed(e_test, to_ref, e_ref, to_test);
    a.boundary_p50_px = percentile(distances, 0.50);
    a.boundary_p95_px = percentile(distances, 0.95);
  } else if (!edges_ref && !edges_test) {
    a.boundary_p50_px = a.boundary_p95_px = 0.0;
  }

  // Interior (kEdgeBandPx or more from the reference's boundary) against the
  // edge band: acne, leak and the continuous measures are the interior's.
  std::size_t acne = 0, leak = 0, edge_flips = 0, lit_pixels = 0, shadowed_pixels = 0;
  double deficit = 0.0, excess = 0.0;
  std::vector<std::uint8_t> interior(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!analysed[i]) continue;
    const bool flipped = lit_ref[i] != lit_test[i];
    if (has_ref && to_ref[i] < kEdgeBandPx) {
      ++a.edge_pixels;
      if (flipped) a.classes[i] = 3, ++edge_flips;
      continue;
    }
    interior[i] = 1;
    ++a.interior_pixels;
    if (flipped) (lit_ref[i] ? acne : leak) += 1, a.classes[i] = lit_ref[i] ? 1 : 2;
    if (v_ref[i] >= 1.0f) ++lit_pixels, deficit += std::max(0.0f, v_ref[i] - v_test[i]);
    if (v_ref[i] <= 0.0f) ++shadowed_pixels, excess += std::max(0.0f, v_test[i] - v_ref[i]);
  }
  if (a.interior_pixels) {
    a.acne_rate = double(acne) / double(a.interior_pixels);
    a.leak_rate = double(leak) / double(a.interior_pixels);
  }
  if (a.edge_pixels) a.edge_error_rate = double(edge_flips) / double(a.edge_pixels);
  if (lit_pixels) a.lit_deficit = deficit / double(lit_pixels);
  if (shadowed_pixels) a.shadow_excess = excess / double(shadowed_pixels);

  // Bins: N·L in tenths (the interior's acne and leak); distance to the
  // reference boundary in octaves of pixels (every flip: the edge band is
  // the first bins).
  const std::vector<double> distance_edges = {0, 1, 2, 4, 8, 16, std::numeric_limits<double>::infinity()};
  for (int k = 0; k < 10; ++k) a.by_ndotl.push_back({k / 10.0, (k + 1) / 10.0});
  for (std::size_t k = 0; k + 1 < distance_edges.size(); ++k)
    a.by_boundary_distance.push_back({distance_edges[k], distance_edges[k + 1]});
  std::vector<std::size_t> acne_n(10), leak_n(10), acne_d(distance_edges.size() - 1), leak_d(distance_edges.size() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!analysed[i]) continue;
    const bool acne_here = lit_ref[i] && !lit_test[i], leak_here = !lit_ref[i] && lit_test[i];
    if (interior[i]) {
      const std::size_t kn = std::min<std::size_t>(9, std::size_t(ndotl[i] * 10.0f));
      ++a.by_ndotl[kn].pixels;
      acne_n[kn] += acne_here;
      leak_n[kn] += leak_here;
    }
    if (!has_ref) continue;
    std::size_t kd = 0;
    while (kd + 2 < distance_edges.size() && to_ref[i] >= distance_edges[kd + 1]) ++kd;
    ++a.by_boundary_distance[kd].pixels;
    acne_d[kd] += acne_here;
    leak_d[kd] += leak_here;
  }
  finish(a.by_ndotl, acne_n, leak_n);
  finish(a.by_boundary_distance, acne_d, leak_d);
  return a;
}

}  // namespace

std::vector<ShadowArtefacts> analyse_shadows(const Image& reference, const Image& test, const PixelMask& mask,
                                             const SceneDescription& scene) {
  std::vector<ShadowArtefacts> out;
  for (const Light& light : scene.lights) {
    const std::string vis = channels::visibility(light.name);
    if (reference.has_channel(vis) && test.has_channel(vis)) out.push_back(analyse_light(reference, test, mask, scene, light));
  }
  return out;
}

}  // namespace duo
