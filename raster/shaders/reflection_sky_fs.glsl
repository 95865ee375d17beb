// Cube capture, background: the environment along each texel's direction,
// drawn first into a face, under the scene's forward draw.
uniform vec3 u_face_forward;  // unit: the face's axis
uniform vec3 u_face_right;    // unit: NDC +x on the face
uniform vec3 u_face_up;       // unit: NDC +y
uniform vec2 u_size;          // the face's texels

layout(location = 0) out vec4 o_radiance;

void main() {
  vec2 ndc = 2.0 * gl_FragCoord.xy / u_size - 1.0;
  o_radiance = vec4(environment_radiance(normalize(u_face_forward + ndc.x * u_face_right + ndc.y * u_face_up)), 1.0);
}
