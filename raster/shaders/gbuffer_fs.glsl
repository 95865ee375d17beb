// G-buffer pass, fragment stage: writes what the lighting pass and the image
// channels need about the visible surface, one concept per attachment.
// The material buffer: materials.glsl, prepended; the texture-map formulas:
// common/shading/shading.glsl, prepended.
uniform vec3 u_camera_position;

// The drawn material's texture maps (raster/textures_gpu.h): bit DUO_MAP_* of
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

in vec3 v_position;
in vec3 v_normal;
flat in uint v_object_id;
flat in uint v_material;
in vec2 v_uv;
in vec4 v_tangent;

// Outputs: gbuffer_outputs.glsl.

bool has_map(int map) { return (u_maps & (1 << map)) != 0; }
// Magnified (λ ≤ 0, GL 4.5 §8.14.2), a lookup is level 0 through the
// magnification filter, anisotropy or not. llvmpipe (Mesa 22.3) still takes
// its anisotropic probes there, even through textureLod, scattering a
// magnified texel's bilinear ramp by up to 0.15, so magnified lookups go
// through a sampler without anisotropy; on a conformant driver both give the same.
vec4 map_lookup(sampler2D map, sampler2D magnified, int k) {
  vec2 uv = (u_map_transform[k] * vec3(v_uv, 1.0)).xy;
  // Both outside any branch: implicit derivatives need uniform control flow.
  vec4 minified = texture(map, uv);
  vec4 near = texture(magnified, uv);
  return textureQueryLod(map, uv).y <= 0.0 ? near : minified;
}

void main() {
  vec3 to_camera = u_camera_position - v_position;
  vec3 n = v_normal;
  bool front = dot(n, to_camera) > 0.0;  // the side the vertex normals face
  // Vertex normals that cancel (a crease interpolated to zero) fall back to
  // the geometric normal, from the screen derivatives of the position.
  if (dot(n, n) < 1e-12) n = cross(dFdx(v_position), dFdy(v_position));
  n = normalize(n);
  // u_maps is uniform over the draw, so every lookup below has its derivatives.
  if (has_map(DUO_MAP_NORMAL))
    n = normal_from_map(n, v_tangent, map_lookup(u_normal_map, u_normal_map_magnified, DUO_MAP_NORMAL).rgb, u_normal_scale);
  if (dot(n, to_camera) < 0.0) n = -n;  // the channel's normal faces the camera

  GpuMaterial material = u_materials[v_material];
  vec4 albedo = material.albedo_type;
  if (has_map(DUO_MAP_BASE_COLOR)) albedo.rgb *= map_lookup(u_base_color_map, u_base_color_map_magnified, DUO_MAP_BASE_COLOR).rgb;
  vec2 metallic_roughness = material.specular.xy;
  if (has_map(DUO_MAP_METALLIC_ROUGHNESS))
    metallic_roughness *= map_lookup(u_metallic_roughness_map, u_metallic_roughness_map_magnified, DUO_MAP_METALLIC_ROUGHNESS).bg;
  float occlusion = has_map(DUO_MAP_OCCLUSION)
                        ? occlusion_from_map(map_lookup(u_occlusion_map, u_occlusion_map_magnified, DUO_MAP_OCCLUSION).r, u_occlusion_strength)
                        : 1.0;
  // An emitter's map value where a metallic-roughness surface keeps its
  // metallic, roughness and occlusion (the lighting pass reads it by type).
  if (has_map(DUO_MAP_EMISSIVE)) {
    vec3 emission = map_lookup(u_emissive_map, u_emissive_map_magnified, DUO_MAP_EMISSIVE).rgb;
    metallic_roughness = emission.rg;
    occlusion = emission.b;
  }
  o_position = vec4(v_position, length(to_camera));
  o_normal = vec4(n, occlusion);
  o_albedo = albedo;
  // The back of a one-sided emitter is dark, as the ray tracers' area_hit has it.
  bool dark_back = material.emission.a > 0.5 && !front;
  o_ids = uvec4(v_object_id, v_material | (dark_back ? uint(DUO_MATERIAL_DARK_BACK) : 0u),
                floatBitsToUint(metallic_roughness.x), floatBitsToUint(metallic_roughness.y));
}
