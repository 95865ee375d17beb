// G-buffer pass, fragment stage: writes what the lighting pass and the image
// channels need about the visible surface, one concept per attachment.
// The material buffer: materials.glsl, prepended.
uniform vec3 u_camera_position;

in vec3 v_position;
in vec3 v_normal;
flat in uint v_object_id;
flat in uint v_material;

// Outputs: gbuffer_outputs.glsl.

void main() {
  vec3 to_camera = u_camera_position - v_position;
  vec3 n = v_normal;
  bool front = dot(n, to_camera) > 0.0;  // the side the vertex normals face
  // Vertex normals that cancel (a crease interpolated to zero) fall back to
  // the geometric normal, from the screen derivatives of the position.
  if (dot(n, n) < 1e-12) n = cross(dFdx(v_position), dFdy(v_position));
  n = normalize(n);
  if (dot(n, to_camera) < 0.0) n = -n;  // the channel's normal faces the camera

  GpuMaterial material = u_materials[v_material];
  o_position = vec4(v_position, length(to_camera));
  o_normal = vec4(n, 0.0);
  o_albedo = material.albedo_type;
  // The back of a one-sided emitter is dark, as the ray tracers' area_hit has it.
  bool dark_back = material.emission.a > 0.5 && !front;
  o_ids = uvec2(v_object_id, v_material | (dark_back ? uint(DUO_MATERIAL_DARK_BACK) : 0u));
}
