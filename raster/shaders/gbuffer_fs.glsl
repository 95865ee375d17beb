// G-buffer pass, fragment stage: writes what the lighting pass and the image
// channels need about the visible surface, one concept per attachment.
struct GpuMaterial {
  vec4 albedo_type;  // rgb: the albedo channel; a: DUO_MATERIAL_*
  vec4 emission;     // rgb: emitted radiance; a: 1 = one-sided, emitting towards the vertex normals
  vec4 specular;     // rgb: phong specular reflectance; a: phong exponent
};
layout(std430, binding = DUO_BINDING_MATERIALS) readonly buffer Materials { GpuMaterial u_materials[]; };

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
  o_emission = vec4(material.emission.a > 0.5 && !front ? vec3(0.0) : material.emission.rgb, 0.0);
  o_object_id = v_object_id;
  o_specular = material.specular;
}
