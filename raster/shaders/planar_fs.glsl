// Planar projected shadows, fragment stage (raster/passes/planar_pass.h).
// u_mode: 0 marks the receiver (others discarded), 1 marks every other mesh,
// 2 draws the flattened casters (the receiver discarded: it does not shadow
// itself) as visibility 0.
flat in uint v_object_id;

uniform uint u_receiver;  // the receiver's object id
uniform int u_mode;

layout(location = 0) out vec4 o_mask;

void main() {
  bool receiver = v_object_id == u_receiver;
  if (receiver != (u_mode == 0)) discard;
  o_mask = vec4(0.0);
}
