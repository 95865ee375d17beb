// SSAO: a normal-oriented hemisphere kernel (Crytek's screen-space AO as
// refined by Chapman, "SSAO Tutorial", 2013). ao.samples points within
// ao.radius of the shaded point P, cosine-distributed in direction and
// denser near P, rotated about the normal by a per-pixel angle; a point counts
// as occluded when the G-buffer surface at its pixel is nearer the camera than
// it (it lies inside or behind something). The range check fades occluders
// whose camera distance differs from P's by more than the radius, so a
// foreground object does not darken the background around its outline.
// What it estimates is the occluded fraction of a volume, not of rays: the
// reason it differs from the ray tracer even with many samples.
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_POSITION) uniform sampler2D u_position;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_NORMAL) uniform sampler2D u_normal;

uniform mat4 u_view_projection;  // world → clip, the G-buffer's
uniform vec3 u_camera_position;
uniform float u_radius;          // world units
uniform int u_samples;
uniform float u_pixel_angle;     // radians per pixel at the image centre: 2·tan(vfov/2)/height

layout(location = 0) out float o_ao;

// Base-b radical inverse of i: the kernel's low-discrepancy coordinates.
float radical_inverse(int i, int b) {
  float inv = 1.0 / float(b), f = inv, r = 0.0;
  for (int k = i; k > 0; k /= b, f *= inv) r += f * float(k % b);
  return r;
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 p = texelFetch(u_position, pixel, 0);
  if (p.w == 0.0) { o_ao = 1.0; return; }  // background: nothing to occlude
  vec3 n = texelFetch(u_normal, pixel, 0).xyz;
  vec3 t = normalize(abs(n.x) > 0.5 ? cross(n, vec3(0, 1, 0)) : cross(n, vec3(1, 0, 0)));
  vec3 b = cross(n, t);
  vec2 size = vec2(textureSize(u_position, 0));
  float rotation = 6.2831853 * duo_ao_noise(gl_FragCoord.xy);
  float shift = duo_ao_noise(gl_FragCoord.xy + vec2(47.0, 17.0));
  // A G-buffer texel is the surface at its centre, up to half a pixel from
  // where a kernel point projects: depths closer than two pixel footprints
  // (or 1 % of the radius) are the shaded surface itself, not an occluder.
  float bias = max(0.01 * u_radius, 2.0 * p.w * u_pixel_angle);
  float occluded = 0.0;
  for (int i = 0; i < u_samples; ++i) {
    float u1 = (float(i) + 0.5) / float(u_samples);
    float phi = 6.2831853 * radical_inverse(i, 2) + rotation;
    float scale = mix(0.1, 1.0, pow(fract(radical_inverse(i, 3) + shift), 2.0));
    vec3 local = vec3(sqrt(u1) * cos(phi), sqrt(u1) * sin(phi), sqrt(1.0 - u1));  // cosine-distributed
    vec3 s = p.xyz + u_radius * scale * (local.x * t + local.y * b + local.z * n);
    vec4 clip = u_view_projection * vec4(s, 1.0);
    if (clip.w <= 0.0) continue;  // behind the camera: unseen, so unoccluded
    vec2 at = (clip.xy / clip.w * 0.5 + 0.5) * size;
    if (any(lessThan(at, vec2(0.0))) || any(greaterThanEqual(at, size))) continue;  // off screen: unknown
    vec4 q = texelFetch(u_position, ivec2(at), 0);
    if (q.w == 0.0) continue;  // background at that pixel: nothing in front of the point
    float range = smoothstep(0.0, 1.0, u_radius / abs(p.w - q.w));
    occluded += (q.w < distance(s, u_camera_position) - bias ? 1.0 : 0.0) * range;
  }
  o_ao = 1.0 - occluded / float(u_samples);
}
