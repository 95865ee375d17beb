// Forward pass of the reflections, fragment stage: the shading contract
// (common/shading/shading.glsl) at the reflected surface, its texture maps
// applied as the G-buffer applies them, seen from u_eye (the mirrored camera,
// or the cube's probe), every light unshadowed (V = 1: no shadow lookups in
// reflections), the ambient unoccluded:
//   diffuse: Σ lambert_direct + lambert_ambient; phong: Σ phong_direct + phong_ambient;
//   metallic_roughness: Σ metallic_roughness_direct + metallic_roughness_ambient
//   of the environment's mean (the `mean` IBL technique's; no prefiltered cube
//   inside a reflection); emissive: its radiance; mirrors: mirror_ambient of
//   the environment along their reflected ray, the one bounce's end as engines
//   shade a mirror inside a reflection (Whitted's deeper bounces are what this
//   technique lacks), except the mirror this reflection is for (u_own_object),
//   which is not drawn: the planar mirror's own plane, a probe's own sphere
//   seen from inside.
// The radiance is scaled by u_tint (the planar mirror's reflectance; 1 for cubes).
// Prepended: the material buffer (materials.glsl) and the drawn material's
// maps (material_maps.glsl).

// The split-sum's environment-BRDF table (A, B, C) by (n·wo, roughness), bound
// when the scene has metallic-roughness materials.
layout(binding = DUO_UNIT_DFG) uniform sampler2D u_dfg;
uniform int u_light_count;
uniform LightParams u_lights[DUO_MAX_LIGHTS];
uniform vec3 u_ambient;  // the environment's mean radiance, W/(m²·sr)
uniform vec3 u_eye;      // world units
uniform vec3 u_tint;
uniform uint u_own_object;  // the mirror being reflected in (0: none)

in vec3 v_position;
in vec3 v_normal;
flat in uint v_object_id;
flat in uint v_material;
in vec2 v_uv;
in vec4 v_tangent;

layout(location = 0) out vec4 o_radiance;

void main() {
  GpuMaterial m = u_materials[v_material];
  int type = int(m.albedo_type.a + 0.5);
  // Every lookup before any discard or branch: implicit derivatives need uniform control flow.
  vec3 base = vec3(1.0), bump = vec3(0.5, 0.5, 1.0), glow = vec3(1.0);
  vec2 mr = vec2(1.0);
  if (has_map(DUO_MAP_BASE_COLOR))
    base = map_lookup(u_base_color_map, u_base_color_map_magnified, DUO_MAP_BASE_COLOR, v_uv).rgb;
  if (has_map(DUO_MAP_METALLIC_ROUGHNESS))
    mr = map_lookup(u_metallic_roughness_map, u_metallic_roughness_map_magnified, DUO_MAP_METALLIC_ROUGHNESS, v_uv).bg;
  if (has_map(DUO_MAP_NORMAL)) bump = map_lookup(u_normal_map, u_normal_map_magnified, DUO_MAP_NORMAL, v_uv).rgb;
  if (has_map(DUO_MAP_EMISSIVE)) glow = map_lookup(u_emissive_map, u_emissive_map_magnified, DUO_MAP_EMISSIVE, v_uv).rgb;
  if (type == DUO_MATERIAL_MIRROR && v_object_id == u_own_object) discard;
  vec3 p = v_position;
  vec3 wo = normalize(u_eye - p);
  vec3 n = v_normal;
  if (dot(n, n) < 1e-12) n = cross(dFdx(v_position), dFdy(v_position));
  n = normalize(n);
  if (has_map(DUO_MAP_NORMAL)) n = normal_from_map(n, v_tangent, bump, u_normal_scale);
  if (dot(n, wo) < 0.0) n = -n;  // faces the eye, as the G-buffer's normal faces the camera
  vec3 albedo = m.albedo_type.rgb * base;
  vec2 metallic_roughness = m.specular.xy * mr;
  vec3 radiance = m.emission.rgb * glow;
  if (type == DUO_MATERIAL_MIRROR) radiance = mirror_ambient(m.albedo_type.rgb, environment_radiance(reflect(-wo, n)));
  if (type == DUO_MATERIAL_DIFFUSE) radiance = lambert_ambient(albedo, u_ambient);
  if (type == DUO_MATERIAL_PHONG) radiance = phong_ambient(albedo, m.specular.rgb, u_ambient);
  if (type == DUO_MATERIAL_METALLIC_ROUGHNESS) {
    vec3 table = texture(u_dfg, vec2(clamp(dot(n, wo), 0.0, 1.0), metallic_roughness.y)).rgb;
    radiance = metallic_roughness_ambient(albedo, metallic_roughness.x, table, u_ambient, u_ambient);
  }
  if (type == DUO_MATERIAL_DIFFUSE || type == DUO_MATERIAL_PHONG || type == DUO_MATERIAL_METALLIC_ROUGHNESS)
    for (int i = 0; i < u_light_count; ++i) {
      LightSample s = sample_light(u_lights[i], p);
      if (!light_reaches(n, s)) continue;
      if (type == DUO_MATERIAL_DIFFUSE) radiance += lambert_direct(albedo, n, s, 1.0);
      if (type == DUO_MATERIAL_PHONG) radiance += phong_direct(albedo, m.specular.rgb, m.specular.a, n, wo, s, 1.0);
      if (type == DUO_MATERIAL_METALLIC_ROUGHNESS)
        radiance += metallic_roughness_direct(albedo, metallic_roughness.x, metallic_roughness.y, n, wo, s, 1.0);
    }
  o_radiance = vec4(u_tint * radiance, 1.0);
}
