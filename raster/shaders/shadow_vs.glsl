// Shadow pass, vertex stage: positions in the light's clip space (one 2D
// map, or one cube face per draw).
layout(location = DUO_ATTRIBUTE_POSITION) in vec3 a_position;

uniform mat4 u_light_view_projection;

void main() { gl_Position = u_light_view_projection * vec4(a_position, 1.0); }
