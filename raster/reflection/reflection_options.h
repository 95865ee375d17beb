#pragma once
// How the rasterizer shades mirror materials, read from duo::Settings under
// the keys in brackets (the default is the setting's). Every technique fills
// one RGBA32F texture at the G-buffer's size with the radiance each mirror
// pixel sends back via its mirror (reflectance × reflected radiance, 0 on
// other pixels), which the lighting pass uses as the mirror's beauty and
// readback writes as reflection.R/G/B, as the ray tracer's Whitted integrator
// defines the channel. The pass runs, and the channel exists, only when the
// scene has a mirror mesh.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/mesh.h"
#include "common/util/setting_spec.h"
#include "common/util/settings.h"
#include "raster/reflection/reflection_technique.h"

namespace duo::raster {

struct ReflectionOptions {
  // [reflection.technique] a registered technique (raster/reflection/
  // reflection_technique.h): environment (the default), cube_static,
  // cube_dynamic, planar.
  const ReflectionTechniqueType* technique = &reflection_techniques().front();
  // [reflection.resolution] cube_static, cube_dynamic: texels along a cube
  // face's edge, 16…2048 (and at most GL_MAX_CUBE_MAP_TEXTURE_SIZE, checked
  // when rendering). Default 256.
  int resolution = 256;
  // [reflection.cube_samples] cube_static: subsamples per texel edge of the
  // equirect→cube integration (n×n per texel, each weighted by its solid
  // angle), 1…16. Default 4.
  int cube_samples = 4;
  // [reflection.probe] cube_dynamic: [x, y, z], world units: one probe for
  // every mirror. Unset: one probe per mirror mesh, at its bounding box's centre.
  std::optional<glm::vec3> probe;
  // [reflection.parallax] cube_dynamic: correct lookups against a proxy box
  // (Lagarde & Zanuttini, "Local Image-based Lighting With Parallax-corrected
  // Cubemap", SIGGRAPH 2012). Default false.
  bool parallax = false;
  // [reflection.proxy_box] cube_dynamic with parallax: [x0, y0, z0, x1, y1, z1],
  // world units, min corner then max (each min < max). Unset: the scene's bounds.
  std::optional<Bounds3> proxy_box;

  // Reads the settings above; throws InputError naming the key for a bad
  // value, or for a key that the technique would not use.
  static ReflectionOptions read(Settings& settings);
  static std::vector<SettingSpec> settings();  // the declarations read() checks values against
  std::string to_string() const;  // for the image's raster.reflection metadata
};

}  // namespace duo::raster
