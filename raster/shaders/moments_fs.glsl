// Moment pass, fragment stage: the nearest caster's moments (the depth test
// keeps the nearest), as moments_shared.glsl defines them.
in float v_depth;

uniform int u_moments_kind;  // DUO_MOMENTS_*
uniform vec2 u_exponents;    // EVSM: c₊, c₋, already clamped to the format

layout(location = 0) out vec4 o_moments;

void main() {
  float d = clamp(v_depth, 0.0, 1.0);
  if (u_moments_kind == DUO_MOMENTS_EVSM)
    o_moments = evsm_moments(d, u_exponents);
  else  // the derivatives are the depth's change per map texel
    o_moments = vec4(vsm_moments(d, dFdx(d), dFdy(d)), 0.0, 0.0);
}
