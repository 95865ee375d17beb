// Resolve pass (aa > 1), one fragment per image pixel: box-filters the pixel's
// aa × aa block of supersampled samples (the stratum centres) as the ray
// tracer filters its one sample per stratum. Every channel is the block's
// mean; the coverage is the count of samples that see geometry; the object id is the one most samples see, ties going to the one
// seen first, over the first 8 distinct ids (common/render/supersampling.h's
// ObjectIdVote, as the ray tracer votes). Samples are summed in the ray
// tracer's stratum order (rows from the top, each left to right), so the same
// samples give the same floats and the same id.
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_POSITION) uniform sampler2D u_position;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_NORMAL) uniform sampler2D u_normal;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_ALBEDO) uniform sampler2D u_albedo;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_OBJECT_ID) uniform usampler2D u_object_id;
layout(binding = DUO_UNIT_RESOLVE_BEAUTY) uniform sampler2D u_beauty;
layout(binding = DUO_UNIT_RESOLVE_VISIBILITY) uniform sampler2D u_visibility0;
layout(binding = DUO_UNIT_RESOLVE_VISIBILITY + 1) uniform sampler2D u_visibility1;

uniform int u_aa;                  // strata per pixel side
uniform int u_visibility_targets;  // how many visibility targets the lighting pass wrote: 0, 1 or 2

layout(location = DUO_RESOLVED_BEAUTY) out vec4 o_beauty;
layout(location = DUO_RESOLVED_POSITION) out vec4 o_position;
layout(location = DUO_RESOLVED_NORMAL) out vec4 o_normal;
layout(location = DUO_RESOLVED_ALBEDO) out vec4 o_albedo;
layout(location = DUO_RESOLVED_OBJECT_ID) out uvec2 o_object_id;  // the winning id, covered samples
layout(location = DUO_RESOLVED_VISIBILITY) out vec4 o_visibility0;
layout(location = DUO_RESOLVED_VISIBILITY + 1) out vec4 o_visibility1;

const int kMaxIds = 8;  // ObjectIdVote::kMaxIds

void main() {
  // The block of output pixel p is texels aa·p … aa·p + aa − 1 on both axes.
  // GL rows run bottom-up, so stratum row sy (counted from the image's top)
  // is texel row aa − 1 − sy of the block.
  ivec2 block = ivec2(gl_FragCoord.xy) * u_aa;
  vec4 beauty = vec4(0.0), position = vec4(0.0), normal = vec4(0.0), albedo = vec4(0.0);
  vec4 visibility0 = vec4(0.0), visibility1 = vec4(0.0);
  uint ids[kMaxIds];
  int counts[kMaxIds];
  int distinct = 0;
  uint covered = 0u;  // samples that see geometry (id ≠ 0): the pixel's coverage, its alpha
  for (int sy = 0; sy < u_aa; ++sy)
    for (int sx = 0; sx < u_aa; ++sx) {
      ivec2 t = block + ivec2(sx, u_aa - 1 - sy);
      beauty += texelFetch(u_beauty, t, 0);
      position += texelFetch(u_position, t, 0);
      normal += texelFetch(u_normal, t, 0);
      albedo += texelFetch(u_albedo, t, 0);
      if (u_visibility_targets > 0) visibility0 += texelFetch(u_visibility0, t, 0);
      if (u_visibility_targets > 1) visibility1 += texelFetch(u_visibility1, t, 0);
      uint id = texelFetch(u_object_id, t, 0).r;
      if (id != 0u) ++covered;
      int slot = 0;
      while (slot < distinct && ids[slot] != id) ++slot;
      if (slot < distinct) {
        ++counts[slot];
      } else if (distinct < kMaxIds) {
        ids[distinct] = id;
        counts[distinct++] = 1;
      }
    }
  float samples = float(u_aa * u_aa);
  o_beauty = beauty / samples;
  o_position = position / samples;
  o_normal = normal / samples;
  o_albedo = albedo / samples;
  o_visibility0 = visibility0 / samples;
  o_visibility1 = visibility1 / samples;
  int best = 0;
  for (int i = 1; i < distinct; ++i)
    if (counts[i] > counts[best]) best = i;
  o_object_id = uvec2(ids[best], covered);
}
