// Baked AO, applied to the frame: the visible surface's AO, interpolated
// from its vertices or read bilinearly from the dilated lightmap.
layout(binding = DUO_UNIT_AO_BAKE_LIGHTMAP) uniform sampler2D u_lightmap_ao;
uniform bool u_lightmap;
in float v_ao;
in vec2 v_uv;
layout(location = 0) out float o_ao;
void main() { o_ao = u_lightmap ? texture(u_lightmap_ao, v_uv).r : v_ao; }
