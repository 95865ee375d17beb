// Forward pass of the reflections (planar mirrors, cube captures), vertex
// stage: the scene's world-space attributes pass through for shading; the
// position is placed through u_mirror (the reflection about a planar
// mirror's plane, or identity) and the view-projection, and clipped to the
// side of u_clip_plane where dot(plane, (p, 1)) ≥ 0 (the mirror's front).
layout(location = DUO_ATTRIBUTE_POSITION) in vec3 a_position;
layout(location = DUO_ATTRIBUTE_NORMAL) in vec3 a_normal;
layout(location = DUO_ATTRIBUTE_OBJECT_ID) in uint a_object_id;
layout(location = DUO_ATTRIBUTE_MATERIAL) in uint a_material;
layout(location = DUO_ATTRIBUTE_UV) in vec2 a_uv;
layout(location = DUO_ATTRIBUTE_TANGENT) in vec4 a_tangent;

uniform mat4 u_view_projection;
uniform mat4 u_mirror;
uniform vec4 u_clip_plane;  // (n, d), world units; (0, 0, 0, 1) keeps everything

out vec3 v_position;
out vec3 v_normal;
flat out uint v_object_id;
flat out uint v_material;
out vec2 v_uv;
out vec4 v_tangent;
out float gl_ClipDistance[1];

void main() {
  v_position = a_position;
  v_normal = a_normal;
  v_object_id = a_object_id;
  v_material = a_material;
  v_uv = a_uv;
  v_tangent = a_tangent;
  gl_ClipDistance[0] = dot(u_clip_plane, vec4(a_position, 1.0));
  gl_Position = u_view_projection * (u_mirror * vec4(a_position, 1.0));
}
