// Baked AO, depth maps: the scene from one direction, orthographic.
layout(location = DUO_ATTRIBUTE_POSITION) in vec3 a_position;
uniform mat4 u_map;  // as u_map_matrix[k] of ao_bake_shared.glsl, the same matrix
void main() { gl_Position = u_map * vec4(a_position, 1.0); }
