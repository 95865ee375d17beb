// Moment pass, vertex stage: positions in the light's clip space, and the
// light's linear depth d for the moments (moment_matrix's z row, not divided
// by w: raster/passes/moment_pass.h). d is linear in world position, so its
// perspective-correct interpolation is exact across a spot light's map too.
layout(location = DUO_ATTRIBUTE_POSITION) in vec3 a_position;

uniform mat4 u_light_view_projection;
uniform mat4 u_moment_matrix;

out float v_depth;

void main() {
  vec4 p = vec4(a_position, 1.0);
  gl_Position = u_light_view_projection * p;
  v_depth = (u_moment_matrix * p).z;
}
