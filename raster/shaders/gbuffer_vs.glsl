// G-buffer pass, vertex stage: world-space attributes pass through; the
// camera's reversed-Z view-projection places them.
//
// Camera-relative projection (raster.camera_relative, default true): the
// view-projection is the camera's built around u_origin (the camera position,
// so its translation is ~0), and the vertex is rebased before the transform.
// a_position − u_origin is exact in float for a vertex within a factor 2 of
// the origin on each axis (Sterbenz), i.e. every vertex near a far-away
// camera, so the transform only ever sees small numbers: no cancellation of
// ~|p|·2⁻²⁴ (6 cm at 10⁶) between the matrix's translation and p. With the
// setting off u_origin is 0 and u_view_projection the world one.
layout(location = DUO_ATTRIBUTE_POSITION) in vec3 a_position;
layout(location = DUO_ATTRIBUTE_NORMAL) in vec3 a_normal;
layout(location = DUO_ATTRIBUTE_OBJECT_ID) in uint a_object_id;
layout(location = DUO_ATTRIBUTE_MATERIAL) in uint a_material;

uniform mat4 u_view_projection;  // from u_origin-relative positions
uniform vec3 u_origin;           // world units; 0 without camera-relative projection

out vec3 v_position;
out vec3 v_normal;
flat out uint v_object_id;
flat out uint v_material;

void main() {
  v_position = a_position;
  v_normal = a_normal;
  v_object_id = a_object_id;
  v_material = a_material;
  precise vec3 relative = a_position - u_origin;
  gl_Position = u_view_projection * vec4(relative, 1.0);
}
