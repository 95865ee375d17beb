// The split-sum approximation (Karis, "Real Shading in Unreal Engine 4",
// SIGGRAPH 2013 course notes): L_spec from the environment prefiltered with
// the GGX lobe for the surface's roughness, read along the reflected
// (or, by default, its dominant direction) at mip roughness·(levels − 1); L_diff from nine spherical-harmonic
// coefficients of the irradiance (raster/ibl/prefiltered_environment.h).
// Optionally Fdez-Agüera's multiple-scattering term and Lagarde's specular
// occlusion (common/shading/shading.glsl).
//
// The prefiltered cube is built on the CPU each frame (the environment may
// change between frames) and timed by the wall clock as "ibl_prefilter".
//
// Parameters:
//   ibl.size                int, default 64: cube texels per face edge at roughness 0 (power of two, 8…256)
//   ibl.dominant_direction  bool, default true: read along the lobe's dominant direction (Lagarde 2014)
//   ibl.multiscatter        bool, default false: add the multiple-scattering term
//   ibl.specular_occlusion  bool, default false: scale L_spec by the specular occlusion of the AO technique's AO
#include <chrono>

#include "common/util/error.h"
#include "raster/frame_passes.h"
#include "raster/ibl/ibl_options.h"
#include "raster/ibl/ibl_technique.h"
#include "raster/ibl/prefiltered_environment.h"
#include "raster/shaders/raster_shared.h"

namespace duo::raster {
namespace {

using Type = SettingSpec::Type;
const SettingSpec kSize{.key = "ibl.size", .type = Type::Integer, .fallback = 64, .lo = 8, .hi = 256,
                        .unit = "texels", .doc = "split_sum: per side of each cube face at roughness 0 (a power of two)"};
const SettingSpec kDominantDirection{.key = "ibl.dominant_direction", .type = Type::Flag, .fallback = true,
                                     .doc = "split_sum: read the cube along the lobe's dominant direction (Lagarde 2014)"};
const SettingSpec kMultiscatter{.key = "ibl.multiscatter", .type = Type::Flag, .fallback = false,
                                .doc = "split_sum: add the multiple-scattering term (Fdez-Agüera 2019)"};
const SettingSpec kSpecularOcclusion{.key = "ibl.specular_occlusion", .type = Type::Flag, .fallback = false,
                                     .doc = "split_sum: specular occlusion from the AO technique's AO (Lagarde 2014)"};

// The prefiltered levels as one mipmapped cube texture.
gl::Texture upload_levels(const PrefilteredEnvironment& p) {
  const int size = p.levels.front().size, levels = int(p.levels.size());
  gl::Texture texture = gl::create_texture(GL_TEXTURE_CUBE_MAP);
  glTextureStorage2D(texture.get(), levels, GL_RGB32F, size, size);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  for (int m = 0; m < levels; ++m) {
    const CubeImage& level = p.levels[std::size_t(m)];
    for (int face = 0; face < 6; ++face)  // DSA cube maps take the face as the layer
      glTextureSubImage3D(texture.get(), m, 0, 0, face, level.size, level.size, 1, GL_RGB, GL_FLOAT,
                          level.faces[std::size_t(face)].data());
  }
  glTextureParameteri(texture.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTextureParameteri(texture.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(texture.get(), GL_TEXTURE_MAX_LEVEL, levels - 1);
  return texture;
}

void prepare(Frame& f) {
  f.errors.check();
  f.errors.set_pass("ibl_prefilter");
  const auto start = std::chrono::steady_clock::now();
  const PrefilteredEnvironment prefiltered = prefilter_environment(f.scene.environment, f.ibl_options.size);
  f.ibl_cube = upload_levels(prefiltered);
  glFinish();
  f.errors.check();
  f.timer.add("ibl_prefilter", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  f.extras.ibl = IblLighting{.mode = shared::DUO_IBL_SPLIT_SUM,
                             .cube = f.ibl_cube.get(),
                             .levels = int(prefiltered.levels.size()),
                             .sh = prefiltered.sh,
                             .dominant_direction = f.ibl_options.dominant_direction,
                             .multiscatter = f.ibl_options.multiscatter,
                             .specular_occlusion = f.ibl_options.specular_occlusion};
}

}  // namespace

IblTechniqueType split_sum_ibl() {
  return {.name = "split_sum",
          .summary = "GGX-prefiltered cube map and SH9 irradiance with the DFG table (Karis 2013)",
          .settings = [] { return std::vector<SettingSpec>{kSize, kDominantDirection, kMultiscatter, kSpecularOcclusion}; },
          .read =
              [](Settings& s, IblOptions& o) {
                o.size = read_setting(s, kSize).get<int>();
                if ((o.size & (o.size - 1)) != 0)
                  throw InputError("--set ibl.size=" + std::to_string(o.size) + ": must be a power of two");
                o.dominant_direction = read_setting(s, kDominantDirection).get<bool>();
                o.multiscatter = read_setting(s, kMultiscatter).get<bool>();
                o.specular_occlusion = read_setting(s, kSpecularOcclusion).get<bool>();
              },
          .describe =
              [](const IblOptions& o) {
                return "split_sum size=" + std::to_string(o.size) +
                       (o.dominant_direction ? " dominant_direction" : " mirror_direction") +
                       (o.multiscatter ? " multiscatter" : "") +
                       (o.specular_occlusion ? " specular_occlusion" : "");
              },
          .prepare = prepare};
}

}  // namespace duo::raster
