// Shadow pass, fragment stage with the slope-scaled bias computed here
// instead of by glPolygonOffset (shadow.slope_bias_in_shader, or a clamp the
// driver cannot apply): the offset GL 4.5 §14.6.5 defines,
//   o = factor·DZ + units·r,  DZ = max(|∂z/∂x|, |∂z/∂y|),
// clamped to `clamp` as glPolygonOffsetClamp does (GL 4.6 §14.6.5), then
// added away from the light. DZ comes from the screen derivatives of the
// fragment's window depth, exact for a planar triangle. r is the format's
// depth step: 2^−bits for unorm; for float32 GL takes 2^(e − 23) with e the
// exponent of the primitive's largest depth, here the fragment's own (within
// a factor of 2 of it). Writing gl_FragDepth turns off early depth tests, the
// cost of this path.

uniform float u_slope_factor;  // multiples of DZ
uniform float u_slope_units;   // depth steps r
uniform float u_slope_clamp;   // the largest offset, depth-range units; 0: none
uniform int u_depth_format;    // DUO_SHADOW_DEPTH_*
uniform float u_away;          // +1 standard depth (away = larger), −1 reversed

void main() {
  float z = gl_FragCoord.z;
  float dz = max(abs(dFdx(z)), abs(dFdy(z)));
  int exponent;  // z = m·2^exponent, m in [0.5, 1): the IEEE exponent is exponent − 1
  frexp(max(z, 1e-30), exponent);
  float r = u_depth_format == DUO_SHADOW_DEPTH_UNORM16   ? exp2(-16.0)
            : u_depth_format == DUO_SHADOW_DEPTH_UNORM24 ? exp2(-24.0)
                                                         : exp2(float(exponent - 24));
  float offset = u_slope_factor * dz + u_slope_units * r;
  if (u_slope_clamp > 0.0) offset = min(offset, u_slope_clamp);
  gl_FragDepth = clamp(z + u_away * offset, 0.0, 1.0);
}
