// Reflection apply pass: per mirror pixel of the G-buffer, the radiance it
// sends back via its mirror, reflectance × L(r), r the camera ray reflected
// about the pixel's normal, L from the environment (analytic) or a cube map.
// Other pixels are discarded (the target keeps what earlier draws wrote); with
// u_object ≠ 0 only that mesh's pixels are written (one probe per mirror, or
// the stencil marks of a planar mirror).
//
// Parallax correction (Lagarde & Zanuttini 2012): the reflected ray from p is
// cut at its exit from the proxy box and the cube is read towards that point
// from the probe, so a cube captured at one point serves mirrors elsewhere
// in a box-shaped room.
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_POSITION) uniform sampler2D u_position;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_NORMAL) uniform sampler2D u_normal;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_ALBEDO) uniform sampler2D u_albedo;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_OBJECT_ID) uniform usampler2D u_object_id;
layout(binding = DUO_UNIT_REFLECTION_CUBE) uniform samplerCube u_cube;

uniform int u_mode;              // DUO_REFLECTION_*
uniform uint u_object;           // 0: every mirror pixel; else only this object id's
uniform vec3 u_camera_position;  // world units
uniform bool u_parallax;         // cube: correct r against the proxy box
uniform vec3 u_probe;            // cube: where it was captured, world units
uniform vec3 u_box_min;          // parallax: the proxy box, world units
uniform vec3 u_box_max;

layout(location = 0) out vec4 o_reflection;

// The cube lookup direction for the reflected ray (p, r).
vec3 cube_lookup(vec3 p, vec3 r) {
  if (!u_parallax) return r;
  vec3 exit = max((u_box_max - p) / r, (u_box_min - p) / r);  // per axis, the slab's far side
  float t = min(min(exit.x, exit.y), exit.z);
  if (!(t > 0.0)) return r;  // p outside the box: nothing to correct against
  return p + t * r - u_probe;
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 position = texelFetch(u_position, pixel, 0);
  vec4 albedo_type = texelFetch(u_albedo, pixel, 0);
  if (position.w <= 0.0 || int(albedo_type.a + 0.5) != DUO_MATERIAL_MIRROR) discard;
  if (u_object != 0u && texelFetch(u_object_id, pixel, 0).r != u_object) discard;
  vec3 p = position.xyz;
  vec3 n = texelFetch(u_normal, pixel, 0).xyz;
  vec3 r = reflect(-normalize(u_camera_position - p), n);
  vec3 radiance = u_mode == DUO_REFLECTION_CUBE ? textureLod(u_cube, cube_lookup(p, r), 0.0).rgb
                                                : environment_radiance(r);
  o_reflection = vec4(mirror_ambient(albedo_type.rgb, radiance), 1.0);
}
