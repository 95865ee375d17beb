// The drawn material's texture maps (raster/material_maps.h), for the passes
// that shade the scene's surfaces (the G-buffer, the reflections' forward
// pass), bound by GpuScene::draw_with_maps: bit DUO_MAP_* of
// u_maps set for each it has, its KHR_texture_transform, normal scale and
// occlusion strength. Mipmapped and anisotropic as its sampler says.
uniform int u_maps;
uniform mat3 u_map_transform[DUO_MAP_COUNT];
uniform float u_normal_scale;
uniform float u_occlusion_strength;
layout(binding = DUO_UNIT_MAPS + DUO_MAP_BASE_COLOR) uniform sampler2D u_base_color_map;
layout(binding = DUO_UNIT_MAPS + DUO_MAP_METALLIC_ROUGHNESS) uniform sampler2D u_metallic_roughness_map;
layout(binding = DUO_UNIT_MAPS + DUO_MAP_NORMAL) uniform sampler2D u_normal_map;
layout(binding = DUO_UNIT_MAPS + DUO_MAP_OCCLUSION) uniform sampler2D u_occlusion_map;
layout(binding = DUO_UNIT_MAPS + DUO_MAP_EMISSIVE) uniform sampler2D u_emissive_map;
// The same maps through samplers without anisotropy, for magnification (below).
layout(binding = DUO_UNIT_MAPS + DUO_MAP_COUNT + DUO_MAP_BASE_COLOR) uniform sampler2D u_base_color_map_magnified;
layout(binding = DUO_UNIT_MAPS + DUO_MAP_COUNT + DUO_MAP_METALLIC_ROUGHNESS)
    uniform sampler2D u_metallic_roughness_map_magnified;
layout(binding = DUO_UNIT_MAPS + DUO_MAP_COUNT + DUO_MAP_NORMAL) uniform sampler2D u_normal_map_magnified;
layout(binding = DUO_UNIT_MAPS + DUO_MAP_COUNT + DUO_MAP_OCCLUSION) uniform sampler2D u_occlusion_map_magnified;
layout(binding = DUO_UNIT_MAPS + DUO_MAP_COUNT + DUO_MAP_EMISSIVE) uniform sampler2D u_emissive_map_magnified;

// DUO_MAPS (the program's variant): false folds every lookup away.
bool has_map(int map) { return DUO_MAPS && (u_maps & (1 << map)) != 0; }
// Magnified (λ ≤ 0, GL 4.5 §8.14.2), a lookup is level 0 through the
// magnification filter, anisotropy or not. llvmpipe (Mesa 22.3) still takes
// its anisotropic probes there, even through textureLod, scattering a
// magnified texel's bilinear ramp by up to 0.15, so magnified lookups go
// through a sampler without anisotropy; on a conformant driver both give the same.
vec4 map_lookup(sampler2D map, sampler2D magnified, int k, vec2 mesh_uv) {
  vec2 uv = (u_map_transform[k] * vec3(mesh_uv, 1.0)).xy;
  // Both outside any branch: implicit derivatives need uniform control flow.
  vec4 minified = texture(map, uv);
  vec4 near = texture(magnified, uv);
  return textureQueryLod(map, uv).y <= 0.0 ? near : minified;
}
