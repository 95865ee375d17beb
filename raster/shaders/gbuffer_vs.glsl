// G-buffer pass, vertex stage: the frame's attributes (camera-relative unless
// raster.camera_relative=false: raster/raster_renderer.cpp) pass through; the
// camera's reversed-Z view-projection places them.
layout(location = DUO_ATTRIBUTE_POSITION) in vec3 a_position;
layout(location = DUO_ATTRIBUTE_NORMAL) in vec3 a_normal;
layout(location = DUO_ATTRIBUTE_OBJECT_ID) in uint a_object_id;
layout(location = DUO_ATTRIBUTE_MATERIAL) in uint a_material;
layout(location = DUO_ATTRIBUTE_UV) in vec2 a_uv;
layout(location = DUO_ATTRIBUTE_TANGENT) in vec4 a_tangent;

uniform mat4 u_view_projection;

out vec3 v_position;
out vec3 v_normal;
flat out uint v_object_id;
flat out uint v_material;
out vec2 v_uv;
out vec4 v_tangent;

void main() {
  v_position = a_position;
  v_normal = a_normal;
  v_object_id = a_object_id;
  v_material = a_material;
  v_uv = a_uv;
  v_tangent = a_tangent;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
