#pragma once
// Which image-based-lighting technique lights metallic-roughness surfaces,
// read from duo::Settings under its key (in brackets).
#include <string>
#include <vector>

#include "common/util/setting_spec.h"
#include "common/util/settings.h"
#include "raster/ibl/ibl_technique.h"

namespace duo::raster {

struct IblOptions {
  // [ibl.technique] a registered technique (raster/ibl/ibl_technique.h):
  // split_sum (the default), mean.
  const IblTechniqueType* technique = &ibl_techniques().front();
  // [ibl.size] split_sum: texels along a cube face's edge at roughness 0, a
  // power of two in 8…256. Default 64.
  int size = 64;
  // [ibl.dominant_direction] split_sum: read the prefiltered cube along the
  // GGX lobe's dominant direction (Lagarde & de Rousiers 2014), not the
  // mirror direction. Default true, as Frostbite and Filament do.
  bool dominant_direction = true;
  // [ibl.multiscatter] split_sum: add Fdez-Agüera's multiple-scattering term. Default false.
  bool multiscatter = false;
  // [ibl.specular_occlusion] split_sum: scale the specular term by Lagarde's
  // specular occlusion of the AO technique's occlusion (no effect without
  // ao.technique). Default false.
  bool specular_occlusion = false;

  // Reads the settings above; throws InputError naming the key for a bad value.
  static IblOptions read(Settings& settings);
  static SettingSpec technique_setting();  // [ibl.technique]
  std::string to_string() const;           // for the image's raster.ibl metadata
};

}  // namespace duo::raster
