#pragma once
// An image-based-lighting technique (ibl.technique=<name>): how the
// rasterizer's ambient term lights metallic-roughness surfaces from the
// environment (diffuse, phong and mirror surfaces keep theirs). Each is one
// file in this folder, registered by one line in ibl_techniques.cpp; a frame
// without metallic-roughness materials runs none.
//
// Every technique shades with metallic_roughness_ambient
// (common/shading/shading.glsl) and the environment-BRDF table; they differ
// in the radiance they give it: L_spec along the reflected direction for the
// roughness and L_diff about the normal (IblLighting below).
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "common/util/setting_spec.h"
#include "common/util/settings.h"
#include "raster/gl/object.h"

namespace duo::raster {

struct IblOptions;
struct Frame;

// What the lighting pass reads (raster/passes/lighting_pass.h).
struct IblLighting {
  int mode = 0;                        // DUO_IBL_MEAN or DUO_IBL_SPLIT_SUM (raster/shaders/raster_shared.glsl)
  GLuint cube = 0;                     // split-sum: the prefiltered cube, a roughness per mip
  int levels = 1;                      // its mip levels: mip m holds roughness m/(levels − 1)
  std::array<glm::vec3, 9> sh{};       // split-sum: the diffuse radiance's SH9 coefficients
  bool dominant_direction = false;     // read L_spec along specular_dominant_direction, not the mirror direction
  bool multiscatter = false;           // add the multiple-scattering term (shading.glsl's multiscatter_ambient)
  bool specular_occlusion = false;     // scale L_spec by specular_occlusion from the AO technique's occlusion
};

struct IblTechniqueType {
  std::string name = {};     // ibl.technique=<name>
  std::string summary = {};  // one line: what it does, its source
  std::vector<SettingSpec> (*settings)() = nullptr;     // the ibl.* keys it reads besides ibl.technique
  void (*read)(Settings&, IblOptions&) = nullptr;        // fills its part of the options
  std::string (*describe)(const IblOptions&) = nullptr;  // for the image's raster.ibl metadata
  void (*prepare)(Frame&) = nullptr;  // fills frame.extras.ibl (and what it owns), timed
};

// Every registered technique, in registration order (ibl_techniques.cpp).
const std::vector<IblTechniqueType>& ibl_techniques();
// The technique named `name`, or nullptr.
const IblTechniqueType* find_ibl_technique(std::string_view name);

}  // namespace duo::raster
