// The receiver's side of a shadow lookup: the biases that move the point or
// its compared depth (raster/shadow/shadow_options.h), then where it lands in
// the light's map (a ShadowCoord, shadow_map.glsl).
//
//   normal_offset (Holbert, "Saying goodbye to shadow acne", GDC 2011): the
//     point moves along its normal N by k·texel·s(θ), texel the world size of
//     a map texel at the receiver and s(θ) = sin θ, 1 − cos θ or 1 for the
//     angle θ between N and the direction to the light. It steps out of the
//     depth error of its own texel, which grows with sin θ;
//   constant: the point moves towards the light by a world distance or a
//     number of texels, or its window depth by a fraction of the depth range;
//   receiver_plane (Isidoro, "Shadow Mapping: GPU-based Tips and
//     Techniques", GDC 2006): each tap compares the depth the receiver's
//     plane has at the tap, depth + ∂depth/∂(s, t)·offset, instead of the
//     receiver's own depth. Isidoro takes ∂depth/∂(s, t) from the screen
//     derivatives of the shadow coordinates; in this deferred pass a pixel's
//     2×2 neighbours may belong to other surfaces (silhouettes), so the
//     gradient is taken from the receiver's plane instead: the G-buffer
//     normal gives two tangents, both are projected into the map one texel
//     away, and the 2×2 system Isidoro solves with screen derivatives is
//     solved with these. The hard filter's one tap is at the nearest texel's
//     centre, so it compares the plane's depth there, where the caster's
//     depth was rasterised; a small epsilon (u_shadow_rpdb_epsilon, 2 depth
//     steps of the format) absorbs the rounding left between the two.
//     Where it fails, measured:
//     - curved meshes: the interpolated shading normal stands in for the
//       facet's, and its tilt from the facet leaves acne on a sphere
//       (scenes/acne-grazing.json's ball; rebuilding the facet normal from
//       the G-buffer's neighbouring positions was tried and was worse:
//       neighbours straddle facet edges, and at grazing light the gradient's
//       sensitivity to the normal, ∝ 1/cos²θ, magnifies their rounding);
//     - concave creases: the plane is extrapolated to texel centres up to a
//       texel away, and where a centre's light ray meets the other surface
//       first it shadows a line along the crease (the Cornell box lit by a
//       point light 1.3 mm under the ceiling: slope+receiver_plane 1.4 %
//       acne along the ceiling's edges, slope alone 0.03 %).

uniform int u_shadow_constant_unit;    // DUO_SHADOW_LENGTH_*
uniform float u_shadow_constant_bias;  // in that unit
uniform float u_shadow_normal_bias;    // k, texels
uniform int u_shadow_normal_angle;     // DUO_NORMAL_BIAS_*
uniform float u_shadow_rpdb_epsilon;   // depth-range units

// World size of one map texel at p: fixed for an orthographic map, growing
// with view depth for a perspective one (a cube face is a 90° perspective).
float shadow_texel_world(ShadowParams s, vec3 p) {
  if (!shadow_kind_2d(s.kind)) {
    vec3 d = abs(p - s.eye);
    return s.extent.x * max(max(d.x, d.y), d.z) / u_shadow_resolution;
  }
  if (s.perspective != 0) return s.extent.x * max(dot(p - s.eye, s.forward), 0.0) / u_shadow_resolution;
  return max(s.extent.x, s.extent.y) / u_shadow_resolution;
}

// The point the lookup projects: p moved by the normal offset and the world-
// or texel-unit constant bias. wi: unit direction from p to the light.
vec3 shadow_receiver_point(ShadowParams s, vec3 p, vec3 n, vec3 wi, float texel_world) {
  vec3 q = p;
  if (DUO_SHADOW_BIAS_NORMAL) {
    float cos_theta = clamp(dot(n, wi), 0.0, 1.0);
    float angle = u_shadow_normal_angle == DUO_NORMAL_BIAS_SIN             ? sqrt(1.0 - cos_theta * cos_theta)
                  : u_shadow_normal_angle == DUO_NORMAL_BIAS_ONE_MINUS_COS ? 1.0 - cos_theta
                                                                           : 1.0;
    q += n * (u_shadow_normal_bias * texel_world * angle);
  }
  if (DUO_SHADOW_BIAS_CONSTANT) {
    if (u_shadow_constant_unit == DUO_SHADOW_LENGTH_WORLD) q += wi * u_shadow_constant_bias;
    if (u_shadow_constant_unit == DUO_SHADOW_LENGTH_TEXELS) q += wi * (u_shadow_constant_bias * texel_world);
  }
  return q;
}

// The same on the cube face with major axis `axis` and s, t directions.
vec3 shadow_map_point_cube(ShadowParams s, vec3 x, vec3 axis, vec3 s_dir, vec3 t_dir) {
  vec3 d = x - s.eye;
  float axial = dot(d, axis);
  float n = s.near_far.x, f = s.near_far.y;
  float depth = DUO_SHADOW_REVERSED_Z ? n * (f - axial) / (axial * (f - n))
                                         : ((f + n) / (f - n) - 2.0 * f * n / ((f - n) * axial)) * 0.5 + 0.5;
  return vec3((vec2(dot(d, s_dir), dot(d, t_dir)) / axial * 0.5 + 0.5) * u_shadow_resolution, depth);
}

// The derivative of x's position in a 2D map, (s, t) in texels and window
// depth, along the world vector d. Analytic rather than a
// difference of two projected points: at a texel-sized step the difference
// cancels all but a few bits of coordinates ~10³ texels and depths ~0.5
// (float32), and the plane gradient it feeds lost enough to shadow a flat
// floor: on scenes/acne-grazing.json at 1024² the floor's acne in the
// region of cascade 1 of 4 (texel 0.009 world units against the single
// map's 0.027) was 5604 pixels against 246 with one map; 199 with this.
vec3 shadow_map_derivative_2d(ShadowParams s, vec3 x, vec3 d) {
  vec4 clip = s.view_projection * vec4(x, 1.0);
  vec4 dclip = s.view_projection * vec4(d, 0.0);  // no translation: no large terms to cancel
  vec3 dndc = (dclip.xyz - (clip.xyz / clip.w) * dclip.w) / clip.w;  // the quotient rule; dclip.w = 0 orthographic
  float dz = DUO_SHADOW_REVERSED_Z ? dndc.z : dndc.z * 0.5;
  return vec3(dndc.xy * (0.5 * u_shadow_resolution), dz);
}

// ∂depth/∂(s, t) of the plane through q with normal n (see the top): Isidoro's
// 2×2 solve, fed with the map's images of two tangents of a texel's length
// (the solve is scale-free; the length keeps det's threshold in texels²).
vec2 shadow_plane_gradient(ShadowParams s, vec3 q, vec3 n, float texel_world) {
  vec3 helper = abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  vec3 t1 = normalize(cross(n, helper)) * texel_world;
  vec3 t2 = cross(n, t1);
  vec3 a, b;
  if (shadow_kind_2d(s.kind)) {
    a = shadow_map_derivative_2d(s, q, t1);
    b = shadow_map_derivative_2d(s, q, t2);
  } else {
    vec3 axis, s_dir, t_dir;
    shadow_cube_face(q - s.eye, axis, s_dir, t_dir);
    vec3 m0 = shadow_map_point_cube(s, q, axis, s_dir, t_dir);
    a = shadow_map_point_cube(s, q + t1, axis, s_dir, t_dir) - m0;
    b = shadow_map_point_cube(s, q + t2, axis, s_dir, t_dir) - m0;
  }
  float det = a.x * b.y - a.y * b.x;
  // A plane edge-on to the light has no gradient in the map: its depth is
  // not a function of (s, t) there.
  if (abs(det) < 1e-6) return vec2(0.0);
  return vec2(b.y * a.z - a.y * b.z, a.x * b.z - b.x * a.z) / det;
}

// Where the receiver p (unit normal n, unit direction to the light wi) lands
// in light s's map, with every receiver-side bias applied. False when it
// lands outside the map (then it is lit).
bool shadow_coord(ShadowParams s, vec3 p, vec3 n, vec3 wi, out ShadowCoord c) {
  c.kind = s.kind;
  c.layer = float(s.layer);
  c.uv = vec2(0.0);
  c.st = vec2(0.0);
  c.dir = vec3(0.0);
  c.s_step = vec3(0.0);
  c.t_step = vec3(0.0);
  c.face_origin = vec3(0.0);
  c.gradient = vec2(0.0);
  c.texel_world = shadow_texel_world(s, p);
  vec3 q = shadow_receiver_point(s, p, n, wi, c.texel_world);
  if (shadow_kind_2d(s.kind)) {
    vec4 clip = s.view_projection * vec4(q, 1.0);
    if (clip.w <= 0.0) return false;  // behind a spot light
    vec3 ndc = clip.xyz / clip.w;
    if (!DUO_SHADOW_REVERSED_Z) {
      if (any(greaterThan(abs(ndc), vec3(1.0)))) return false;
      vec3 window = ndc * 0.5 + 0.5;
      c.uv = window.xy;
      c.depth = window.z;
    } else {
      if (any(greaterThan(abs(ndc.xy), vec2(1.0))) || ndc.z < 0.0 || ndc.z > 1.0) return false;
      c.uv = ndc.xy * 0.5 + 0.5;
      c.depth = ndc.z;
    }
  } else {
    // The face the lookup picks is the one whose axis is the major component
    // of the direction, rendered with a 90° perspective of the given near and
    // far, so the receiver's depth on it follows from that component alone.
    vec3 d = q - s.eye;
    float axial = max(max(abs(d.x), abs(d.y)), abs(d.z));
    float n_ = s.near_far.x;
    float f_ = s.near_far.y;
    if (!DUO_SHADOW_REVERSED_Z) {
      float ndc_z = (f_ + n_) / (f_ - n_) - 2.0 * f_ * n_ / ((f_ - n_) * axial);
      if (abs(ndc_z) > 1.0) return false;
      c.depth = ndc_z * 0.5 + 0.5;
    } else {
      float z = n_ * (f_ - axial) / (axial * (f_ - n_));
      if (z < 0.0 || z > 1.0) return false;
      c.depth = z;
    }
    c.dir = d;
    vec3 axis, s_dir, t_dir;
    shadow_cube_face(d, axis, s_dir, t_dir);
    float texel = 2.0 * axial / u_shadow_resolution;  // one texel of the face at the receiver's axial distance
    c.s_step = s_dir * texel;
    c.t_step = t_dir * texel;
  }
  if (DUO_SHADOW_BIAS_CONSTANT && u_shadow_constant_unit == DUO_SHADOW_LENGTH_DEPTH)
    c.depth = shadow_towards_light(c.depth, u_shadow_constant_bias);
  if (DUO_SHADOW_BIAS_PLANE) {
    if (shadow_kind_2d(s.kind)) {
      c.st = c.uv * u_shadow_resolution;
    } else {
      vec3 axis, s_dir, t_dir;
      shadow_cube_face(c.dir, axis, s_dir, t_dir);
      c.st = shadow_map_point_cube(s, q, axis, s_dir, t_dir).xy;
      float axial = dot(c.dir, axis);
      c.face_origin = (axis - s_dir - t_dir) * axial;  // s = t = 0: sc = tc = −|ma|
    }
    c.gradient = shadow_plane_gradient(s, q, n, c.texel_world);
    c.depth = shadow_towards_light(c.depth, u_shadow_rpdb_epsilon);
  }
  return true;
}
