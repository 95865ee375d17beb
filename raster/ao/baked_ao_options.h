#pragma once
// Baked ambient occlusion by rasterization (ao.technique=baked), its settings
// read from duo::Settings under their keys (in brackets), the default beside each.
//
// The baker renders `directions` orthographic depth maps of the whole scene,
// each looking at it from a direction ω_k on the sphere (Fibonacci or jittered
// equal-area strata), and tests every bake point (a vertex, or a lightmap
// texel) against every map: the point sees ω_k when nothing in the map is
// nearer to the map's eye. With n the point's normal,
//   A = Σ_{k: n·ω_k > 0} V_k (n·ω_k) / Σ_{k: n·ω_k > 0} (n·ω_k),
// a quadrature of (1/π)∫ V(ω) cos θ dω over directions of equal solid angle
// (4π/N each); dividing by the cosines actually summed, not by the analytic
// N/4, makes an unoccluded point exactly 1 (Zhukov et al. 1998; the
// depth-map method of GPU Gems 2, ch. 14, Bunnell's variant aside).
//
// Radius: a depth map keeps only the first surface seen from outside the
// scene, i.e. the occluder farthest from the point along ω, so whether some
// occluder lies within a distance r of the point cannot be told from it. The
// baker therefore computes infinite-radius AO (the ray tracer's `ao` with its
// default ao.radius=∞), and refuses ao.radius rather than ignore it.
//
// Limitations: AO is baked for the side the normal faces (a one-sided quad
// seen from behind reads its front's value); in lightmap storage a triangle
// that covers no texel centre keeps no sample and reads 1 (raise
// ao.lightmap_texels_per_unit).
#include <string>
#include <vector>

#include "common/util/setting_spec.h"
#include "common/util/settings.h"

namespace duo::raster {

enum class AoStorage {
  Vertex,    // one value per scene vertex, interpolated across triangles
  Lightmap,  // one value per texel of a lightmap atlas (raster/ao/lightmap_atlas.h), bilinear
};

enum class AoDirectionSet {
  Fibonacci,   // the spherical Fibonacci lattice (González 2010): deterministic, near-uniform
  Stratified,  // one jittered direction per equal-area cell of a z-φ grid (fixed seed)
};

struct BakedAoOptions {
  // [ao.storage] vertex | lightmap.
  AoStorage storage = AoStorage::Vertex;
  // [ao.directions] depth maps, 1 … 4096; unoccluded error falls about as 1/√N.
  int directions = 128;
  // [ao.direction_set] fibonacci | stratified.
  AoDirectionSet direction_set = AoDirectionSet::Fibonacci;
  // [ao.map_resolution] texels per side of each depth map, 16 … GL_MAX_TEXTURE_SIZE.
  // A map spans the scene's bounding sphere, so one texel is 2R/resolution world units.
  int map_resolution = 512;
  // [ao.bias] depth-map texels, 0 … 64: the bake point moves this many texels
  // (world size 2R/map_resolution) along its normal before it is tested (a
  // normal offset, Holbert 2011). Nearest-texel lookups misplace a surface's
  // depth by at most (t/√2)·tan θ, which an offset d clears when
  // d/cos θ > (t/√2)·tan θ, i.e. d > t·sin θ/√2: 0.71 texel for every θ; 1 adds margin.
  float bias = 1.0f;
  // [ao.lightmap_texels_per_unit] lightmap texels per world unit along a face
  // (lightmap storage only), > 0; the atlas must fit GL_MAX_TEXTURE_SIZE.
  // 0 (the default): 256 texels across the scene's bounding-box diagonal, so
  // the default does not depend on the scene's unit.
  float lightmap_texels_per_unit = 0.0f;
  // [ao.export] a path: after the bake, write every bake point's world
  // position, normal and AO there as JSON (raster/ao/baked_ao_export.h); empty: no file.
  std::string export_path;

  // Reads the settings above (only ever with ao.technique=baked); throws
  // InputError naming the key for a bad value, and for ao.radius (see above).
  static BakedAoOptions read(Settings& settings);
  static std::vector<SettingSpec> settings();  // the declarations read() checks values against
  std::string to_string() const;
};

}  // namespace duo::raster
