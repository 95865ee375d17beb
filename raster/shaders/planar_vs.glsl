// Planar projected shadows, vertex stage (raster/passes/planar_pass.h): the
// marking draws place the scene exactly as the G-buffer pass does; the shadow
// draws first flatten it onto the receiver's plane with Blinn's matrix.
layout(location = DUO_ATTRIBUTE_POSITION) in vec3 a_position;
layout(location = DUO_ATTRIBUTE_OBJECT_ID) in uint a_object_id;

uniform mat4 u_view_projection;  // the camera's, reversed depth (camera_view_projection)
uniform mat4 u_projection;       // shadow draws: M = (P·L) I − L Pᵀ
uniform vec4 u_plane;            // shadow draws: the receiver plane, n towards the light
uniform int u_mode;              // DUO_PLANAR_MARK_RECEIVER, _MARK_OTHERS, _SHADOW (planar_fs.glsl)

out float gl_ClipDistance[2];
flat out uint v_object_id;

void main() {
  vec4 x = vec4(a_position, 1.0);
  v_object_id = a_object_id;
  if (u_mode != 2) {
    gl_Position = u_view_projection * x;
    gl_ClipDistance[0] = 1.0;
    gl_ClipDistance[1] = 1.0;
    return;
  }
  vec4 flattened = u_projection * x;
  gl_Position = u_view_projection * flattened;
  gl_ClipDistance[0] = dot(u_plane, x);  // casters behind the plane (as seen from the light) do not project
  gl_ClipDistance[1] = flattened.w;      // nor points beyond a point-like light (w ≤ 0)
}
