// Shadow pass, vertex stage: positions in the light's clip space (one 2D
// map, or one cube face per draw). With shadow.bias_side=caster the constant
// and normal-offset biases move the caster's vertex here (Unity URP's
// ApplyShadowBias): away from the light by the constant bias, inwards along
// its normal by k·texel·s(θ). "texel" is the map texel's world size at the
// vertex, as shadow_receiver.glsl's shadow_texel_world measures it at a
// receiver.
layout(location = DUO_ATTRIBUTE_POSITION) in vec3 a_position;
layout(location = DUO_ATTRIBUTE_NORMAL) in vec3 a_normal;

uniform mat4 u_light_view_projection;
uniform uvec2 u_excluded_vertices;  // an area light's own mesh, [first, end) (LightView::excluded_mesh): clipped away

uniform bool u_caster_bias;           // shadow.bias_side=caster with constant or normal_offset
uniform int u_caster_kind;            // DUO_SHADOW_2D or DUO_SHADOW_CUBE
uniform bool u_caster_perspective;    // spot and cube maps
uniform vec3 u_caster_eye;            // perspective: the light's position
uniform vec3 u_caster_forward;        // unit view axis (a directional light's direction of travel)
uniform float u_caster_texel;         // orthographic: texel world size; perspective: per unit of view depth
uniform float u_caster_constant;         // constant bias in world units along the light's rays
uniform float u_caster_constant_texels;  // constant bias in texels (one of the two is 0)
uniform float u_caster_normal_bias;   // k, texels
uniform int u_caster_normal_angle;    // DUO_NORMAL_BIAS_*

vec3 caster_point(vec3 p, vec3 n) {
  vec3 away = u_caster_perspective ? normalize(p - u_caster_eye) : u_caster_forward;  // the light's ray through p
  float texel = u_caster_texel;
  if (u_caster_kind == DUO_SHADOW_CUBE) {
    vec3 d = abs(p - u_caster_eye);
    texel *= max(max(d.x, d.y), d.z);
  } else if (u_caster_perspective) {
    texel *= max(dot(p - u_caster_eye, u_caster_forward), 0.0);
  }
  // URP's 1 − saturate(N·L) with the vertex normal as given: a face turned
  // from the light gets the whole offset.
  float cos_theta = clamp(dot(n, -away), 0.0, 1.0);
  float angle = u_caster_normal_angle == DUO_NORMAL_BIAS_SIN             ? sqrt(1.0 - cos_theta * cos_theta)
                : u_caster_normal_angle == DUO_NORMAL_BIAS_ONE_MINUS_COS ? 1.0 - cos_theta
                                                                         : 1.0;
  return p + away * (u_caster_constant + u_caster_constant_texels * texel) - n * (u_caster_normal_bias * texel * angle);
}

void main() {
  vec3 p = u_caster_bias ? caster_point(a_position, normalize(a_normal)) : a_position;
  gl_Position = u_light_view_projection * vec4(p, 1.0);
  uint vertex = uint(gl_VertexID);
  gl_ClipDistance[0] = vertex >= u_excluded_vertices.x && vertex < u_excluded_vertices.y ? -1.0 : 1.0;
}
