// GTAO: ground-truth-based ambient occlusion, the horizon formulation of
// Jimenez, Wu, Pesce and Jarabo, "Practical Realtime Strategies for Accurate
// Indirect Occlusion" (2016). Per pixel, ao.slices planes through the view
// vector V, each along a screen direction rotated per pixel; in each plane
// the highest horizon within ao.radius on either side (steps along the
// screen line, world positions from the G-buffer), then the visible arc
// between the two horizons integrated in closed form against the cosine of
// the normal projected into the plane, weighted by that projection's length:
// the cosine-weighted visibility the ray tracer's `ao` estimates.
//
// The slice plane is exact for a pinhole camera: the screen line through a
// pixel along d back-projects to the plane through the eye spanned by the
// pixel's ray and the world direction of d (right·dx + up·dy).
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_POSITION) uniform sampler2D u_position;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_NORMAL) uniform sampler2D u_normal;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_ALBEDO) uniform sampler2D u_albedo;

uniform vec3 u_camera_position;
uniform vec3 u_camera_forward, u_camera_right, u_camera_up;  // the camera frame; screen +y is up
uniform float u_focal_pixels;   // height / (2·tan(vfov/2)): pixels per world unit at view depth 1
uniform float u_radius;         // world units
uniform int u_slices;
uniform int u_steps;            // per side
uniform float u_thickness;      // the thickness heuristic's blend, [0, 1)
uniform bool u_multibounce;
uniform bool u_clamp;           // no blur follows: clamp here

layout(location = 0) out float o_ao;

const float kPi = 3.14159265, kHalfPi = 1.57079633;

// The paper's eq. 10: multi-bounce visibility from single-bounce x and albedo ρ.
float multibounce(float x, float rho) {
  float a = 2.0404 * rho - 0.3324, b = -4.7951 * rho + 0.6417, c = 2.7552 * rho + 0.6903;
  return max(x, ((x * a + b) * x + c) * x);
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 p = texelFetch(u_position, pixel, 0);
  if (p.w == 0.0) { o_ao = 1.0; return; }  // background: nothing to occlude
  vec3 n = texelFetch(u_normal, pixel, 0).xyz;
  vec3 v = (u_camera_position - p.xyz) / p.w;
  ivec2 size = textureSize(u_position, 0);
  // The radius on screen; steps are spread over it, the first a pixel out.
  float radius_pixels = u_radius * u_focal_pixels / dot(p.xyz - u_camera_position, u_camera_forward);
  float angle_noise = duo_ao_noise(gl_FragCoord.xy);
  float step_noise = duo_ao_noise(gl_FragCoord.xy + vec2(47.0, 17.0));

  float visibility = 0.0;
  for (int k = 0; k < u_slices; ++k) {
    float phi = (float(k) + angle_noise) * kPi / float(u_slices);
    vec2 d = vec2(cos(phi), sin(phi));
    vec3 direction = d.x * u_camera_right + d.y * u_camera_up;
    vec3 ortho = normalize(direction - dot(direction, v) * v);  // in the slice plane, ⊥ v
    vec3 axis = cross(ortho, v);                                // the plane's normal
    vec3 projected = n - axis * dot(n, axis);
    float projected_length = length(projected);
    if (projected_length < 1e-6) continue;  // the normal is the plane's: no arc faces it
    float cos_n = clamp(dot(projected, v) / projected_length, -1.0, 1.0);
    float angle_n = sign(dot(ortho, projected)) * acos(cos_n);  // n's angle from v, + toward +d

    // Horizon cosines, side 0 along +d and side 1 along −d, starting at the
    // tangent plane: with nothing found the whole hemisphere is open.
    vec2 horizon = vec2(cos(angle_n + kHalfPi), cos(angle_n - kHalfPi));
    for (int side = 0; side < 2; ++side) {
      vec2 along = side == 0 ? d : -d;
      float lowest = horizon[side];
      for (int j = 0; j < u_steps; ++j) {
        float offset = max(1.0, (float(j) + step_noise) / float(u_steps) * radius_pixels);
        ivec2 at = ivec2(floor(gl_FragCoord.xy + along * offset));
        if (any(lessThan(at, ivec2(0))) || any(greaterThanEqual(at, size))) break;  // off screen: unknown
        vec4 q = texelFetch(u_position, at, 0);
        if (q.w == 0.0) continue;
        vec3 w = q.xyz - p.xyz;
        float len = length(w);
        if (len > u_radius || len < 1e-6 * p.w) continue;  // beyond the radius, as the ray tracer's cut
        float c = dot(w, v) / len;
        // Thickness heuristic: a lower sample pulls the horizon down by the
        // blend, as if the occluder seen before it were thin.
        horizon[side] = c > horizon[side] ? c : max(lowest, mix(horizon[side], c, u_thickness));
      }
    }
    // Horizon angles from v (h0 on −d, h1 on +d), clamped to the hemisphere about n.
    float h0 = angle_n + clamp(-acos(horizon[1]) - angle_n, -kHalfPi, kHalfPi);
    float h1 = angle_n + clamp(acos(horizon[0]) - angle_n, -kHalfPi, kHalfPi);
    float sin_n = sin(angle_n);
    float arc0 = 0.25 * (cos_n + 2.0 * h0 * sin_n - cos(2.0 * h0 - angle_n));
    float arc1 = 0.25 * (cos_n + 2.0 * h1 * sin_n - cos(2.0 * h1 - angle_n));
    visibility += projected_length * (arc0 + arc1);
  }
  // Each slice's term is unbiased only on average over the slice angle
  // (open ground with a tilted normal gives cos n + n·sin n, above 1, in the
  // slice containing the normal and cos n across it), so the clamp to [0, 1]
  // waits for the blur, which averages the rotations first.
  visibility /= float(u_slices);
  if (u_clamp) visibility = clamp(visibility, 0.0, 1.0);
  if (u_multibounce)
    visibility = multibounce(visibility, dot(texelFetch(u_albedo, pixel, 0).rgb, vec3(0.2126, 0.7152, 0.0722)));
  o_ao = visibility;
}
