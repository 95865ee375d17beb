// Moment pass, fragment stage: the nearest caster's moments (the depth test
// keeps the nearest), as the moment filter's shadow_filter_moments defines
// them (raster/shadow/filters/, prepended with DUO_MOMENT_PASS defined).
in float v_depth;

layout(location = 0) out vec4 o_moments;

void main() {
  float d = clamp(v_depth, 0.0, 1.0);
  o_moments = shadow_filter_moments(d, dFdx(d), dFdy(d));  // the derivatives: the depth's change per map texel
}
