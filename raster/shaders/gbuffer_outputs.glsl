// The G-buffer's attachments as fragment outputs (DUO_GBUFFER_* in
// raster_shared.glsl), for every stage that writes a G-buffer: the G-buffer
// pass and the msaa unpack.
layout(location = DUO_GBUFFER_POSITION) out vec4 o_position;
layout(location = DUO_GBUFFER_NORMAL) out vec4 o_normal;
layout(location = DUO_GBUFFER_ALBEDO) out vec4 o_albedo;
layout(location = DUO_GBUFFER_OBJECT_ID) out uvec4 o_ids;  // object id, material word, metallic and roughness bits
