// Baked AO (raster/ao/baked_ao.h): constants its C++ and shaders share
// (included into C++ by raster/ao/baked_ao_shared.h), and the visibility sum
// every bake-point pass runs. The function is compiled only in GLSL.

const int DUO_AO_BAKE_BATCH = 16;               // depth maps per accumulation draw (layers of one array)
const int DUO_AO_BAKE_ATTRIBUTE_LIGHTMAP = 4;   // vec2: the corner's atlas position, texels

#ifdef GL_core_profile
uniform mat4 u_map_matrix[DUO_AO_BAKE_BATCH];  // world → map clip space (orthographic: w = 1, z in [0, 1])
uniform vec3 u_map_direction[DUO_AO_BAKE_BATCH];  // unit, from the scene towards the map's eye
uniform int u_map_count;   // maps of this batch
uniform float u_offset;    // world units: ao.bias × the map's texel
layout(binding = DUO_UNIT_AO_BAKE_MAPS) uniform sampler2DArray u_maps;

// (Σ V_k cos θ_k, Σ cos θ_k) over the batch's directions above the horizon
// of n: V_k = 1 when no depth in map k is nearer its eye than the offset point.
vec2 ao_bake_sum(vec3 p, vec3 n) {
  vec2 sum = vec2(0.0);
  const vec3 q = p + n * u_offset;
  const ivec2 size = textureSize(u_maps, 0).xy;
  for (int k = 0; k < u_map_count; ++k) {
    const float c = dot(n, u_map_direction[k]);
    if (c <= 0.0) continue;  // below the horizon: not part of the hemisphere
    const vec3 m = (u_map_matrix[k] * vec4(q, 1.0)).xyz;
    const ivec2 texel = clamp(ivec2((m.xy * 0.5 + 0.5) * vec2(size)), ivec2(0), size - 1);
    const float nearest = texelFetch(u_maps, ivec3(texel, k), 0).r;
    sum += vec2(m.z <= nearest ? c : 0.0, c);
  }
  return sum;
}
#endif
