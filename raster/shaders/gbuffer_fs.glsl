// G-buffer pass, fragment stage: writes what the lighting pass and the image
// channels need about the visible surface, one concept per attachment.
// Prepended: the material buffer (materials.glsl), the drawn material's maps
// (material_maps.glsl) and the texture-map formulas (common/shading/shading.glsl).
uniform vec3 u_camera_position;

in vec3 v_position;
in vec3 v_normal;
flat in uint v_object_id;
flat in uint v_material;
in vec2 v_uv;
in vec4 v_tangent;

// Outputs: gbuffer_outputs.glsl.

void main() {
  vec3 to_camera = u_camera_position - v_position;
  vec3 n = v_normal;
  bool front = dot(n, to_camera) > 0.0;  // the side the vertex normals face
  // Vertex normals that cancel (a crease interpolated to zero) fall back to
  // the geometric normal, from the screen derivatives of the position.
  if (dot(n, n) < 1e-12) n = cross(dFdx(v_position), dFdy(v_position));
  n = normalize(n);
  // u_maps is uniform over the draw, so every lookup below has its derivatives.
  if (has_map(DUO_MAP_NORMAL)) {
    vec3 texel = map_lookup(u_normal_map, u_normal_map_magnified, DUO_MAP_NORMAL, v_uv).rgb;
    n = normal_from_map(n, v_tangent, texel, u_normal_scale);
  }
  if (dot(n, to_camera) < 0.0) n = -n;  // the channel's normal faces the camera

  GpuMaterial material = u_materials[v_material];
  vec4 albedo = material.albedo_type;
  if (has_map(DUO_MAP_BASE_COLOR))
    albedo.rgb *= map_lookup(u_base_color_map, u_base_color_map_magnified, DUO_MAP_BASE_COLOR, v_uv).rgb;
  vec2 metallic_roughness = material.specular.xy;
  if (has_map(DUO_MAP_METALLIC_ROUGHNESS))
    metallic_roughness *=
        map_lookup(u_metallic_roughness_map, u_metallic_roughness_map_magnified, DUO_MAP_METALLIC_ROUGHNESS, v_uv).bg;
  float occlusion = 1.0;
  if (has_map(DUO_MAP_OCCLUSION)) {
    float texel = map_lookup(u_occlusion_map, u_occlusion_map_magnified, DUO_MAP_OCCLUSION, v_uv).r;
    occlusion = occlusion_from_map(texel, u_occlusion_strength);
  }
  // An emitter's map value where a metallic-roughness surface keeps its
  // metallic, roughness and occlusion (the lighting pass reads it by type).
  if (has_map(DUO_MAP_EMISSIVE)) {
    vec3 emission = map_lookup(u_emissive_map, u_emissive_map_magnified, DUO_MAP_EMISSIVE, v_uv).rgb;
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
