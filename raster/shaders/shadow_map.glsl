// Shadow maps as the lighting pass reads them: the samplers, each light's
// parameters, where a world point lands in its map, and the two kinds of tap
// the filters are built from. The receiver-side biases that move the point
// first live in shadow_receiver.glsl; the filters in shadow_<filter>.glsl.
//
// The configuration switches (DUO_SHADOW_FILTER, DUO_SHADOW_REVERSED_Z,
// DUO_SHADOW_BIAS_CONSTANT, _NORMAL, _PLANE) are constants of the program
// variant (raster/passes/lighting_pass.cpp): llvmpipe runs both sides of a
// branch on a uniform, so a configuration that is a uniform costs every
// filter's code in every frame; as constants the compiler drops what is off.
//
// Depth values are window depths in [0, 1] as the shadow pass stored them:
// standard depth (clip z in [-1, 1], window = 0.5·ndc + 0.5, nearer is
// smaller) or, with shadow.reversed_z, clip z in [0, w] with near → 1 and
// far → 0 (nearer is larger). Either way a reversed window depth is
// 1 − the standard one, which the linearisation below uses. Points outside a
// map count as lit: nothing there was rendered to cast.

// Whether a map of `kind` (2D or cube) is 2D: a constant where the frame's
// lights use one kind only (DUO_SHADOW_MAPS_2D, _CUBE), so the other kind's
// code is compiled out.
bool shadow_kind_2d(int kind) { return DUO_SHADOW_MAPS_2D && (!DUO_SHADOW_MAPS_CUBE || kind == DUO_SHADOW_2D); }

layout(binding = DUO_UNIT_SHADOW_2D) uniform sampler2DArray u_shadow_maps;                    // nearest, raw depth
layout(binding = DUO_UNIT_SHADOW_CUBE) uniform samplerCubeArray u_shadow_cubes;               // nearest, raw depth
layout(binding = DUO_UNIT_SHADOW_2D_COMPARE) uniform sampler2DArrayShadow u_shadow_maps_cmp;  // bilinear compare
layout(binding = DUO_UNIT_SHADOW_CUBE_COMPARE) uniform samplerCubeArrayShadow u_shadow_cubes_cmp;

struct ShadowParams {
  int kind;              // DUO_SHADOW_*
  int layer;             // layer of the 2D array, or cube of the cube array
  mat4 view_projection;  // DUO_SHADOW_2D: world to the light's clip space (reversed when DUO_SHADOW_REVERSED_Z)
  vec2 near_far;         // near and far along the view axis (every cube face), world units
  int perspective;       // 1: spot or cube map; 0: orthographic (directional)
  vec3 eye;              // perspective: the light's position
  vec3 forward;          // DUO_SHADOW_2D: unit view axis
  vec2 extent;           // map width, height: world units (orthographic) or per unit view depth (perspective)
  float light_size;      // PCSS: tan(angular radius) (directional) or the emitter's radius (world units)
};

uniform float u_shadow_resolution;  // texels per side of every map (per face of a cube)

// Whether a receiver at window depth `reference` is lit past a caster stored at `stored`.
bool shadow_lit(float reference, float stored) {
  return DUO_SHADOW_REVERSED_Z ? reference >= stored : reference <= stored;
}

// Moves a window depth towards the light by `amount` (depth-range units).
float shadow_towards_light(float depth, float amount) {
  return DUO_SHADOW_REVERSED_Z ? depth + amount : depth - amount;
}

// View depth (world units along the view axis; a cube face's axial distance)
// of a window depth of the light's map.
float shadow_linear_depth(ShadowParams s, float window) {
  float z = DUO_SHADOW_REVERSED_Z ? 1.0 - window : window;
  float n = s.near_far.x, f = s.near_far.y;
  if (s.perspective == 0) return n + z * (f - n);
  return 2.0 * f * n / ((f + n) - (2.0 * z - 1.0) * (f - n));
}

// The window depth of a cube face's perspective at axial distance `axial`.
// Returns a value outside [0, 1] beyond the near and far planes.
float shadow_cube_depth(vec2 near_far, float axial) {
  float n = near_far.x, f = near_far.y;
  if (DUO_SHADOW_REVERSED_Z) return n * (f - axial) / (axial * (f - n));
  float ndc_z = (f + n) / (f - n) - 2.0 * f * n / ((f - n) * axial);
  return ndc_z * 0.5 + 0.5;
}

// GL's cube-map face for direction d (OpenGL 4.5 core §8.13, table 8.19): the
// major axis `axis` (unit, signed), and the world directions along which the
// face's s and t coordinates grow.
void shadow_cube_face(vec3 d, out vec3 axis, out vec3 s_dir, out vec3 t_dir) {
  vec3 a = abs(d);
  if (a.x >= a.y && a.x >= a.z) {
    axis = vec3(sign(d.x), 0.0, 0.0);
    s_dir = vec3(0.0, 0.0, -sign(d.x));
    t_dir = vec3(0.0, -1.0, 0.0);
  } else if (a.y >= a.z) {
    axis = vec3(0.0, sign(d.y), 0.0);
    s_dir = vec3(1.0, 0.0, 0.0);
    t_dir = vec3(0.0, 0.0, sign(d.y));
  } else {
    axis = vec3(0.0, 0.0, sign(d.z));
    s_dir = vec3(sign(d.z), 0.0, 0.0);
    t_dir = vec3(0.0, -1.0, 0.0);
  }
}

// Where a receiver lands in its light's map, and what the filters need there.
struct ShadowCoord {
  int kind;             // DUO_SHADOW_2D or DUO_SHADOW_CUBE
  float layer;
  vec2 uv;              // DUO_SHADOW_2D: texture coordinates of the layer
  vec2 st;              // position on the layer (cube: on the face) in texels, set with receiver_plane only
  vec3 dir;             // DUO_SHADOW_CUBE: the lookup direction, receiver − light
  vec3 s_step, t_step;  // DUO_SHADOW_CUBE: one texel along the face's s and t, in units of dir
  vec3 face_origin;     // DUO_SHADOW_CUBE, with receiver_plane: dir of the face's texel corner (0, 0)
  float depth;          // the receiver's window depth, after the depth-range biases
  vec2 gradient;        // receiver plane: ∂depth/∂texel along s and t (0 unless receiver_plane)
  float texel_world;    // world size of one texel at the receiver
  // Set by shadow_prepare_taps (below), which the PCF-family filters call
  // first; shadow_coord and the hard filter leave them unset.
  vec3 tap_s, tap_t;    // DUO_SHADOW_CUBE: one tap step, perpendicular to dir (see shadow_cube_tap)
  vec3 plane;           // DUO_SHADOW_CUBE with receiver_plane: N with N·(x − eye) = 1 on the receiver's plane
  vec2 depth_map;       // DUO_SHADOW_CUBE with receiver_plane: window = x + y/axial on every face
  float plane_bias;     // DUO_SHADOW_CUBE with receiver_plane: c.depth − the plane's own depth at the receiver
};

// The reference depth for a tap `offset` texels from the receiver: the
// receiver's depth, tilted along its plane when the gradient is set.
float shadow_reference(ShadowCoord c, vec2 offset) {
  return c.depth + dot(c.gradient, offset);
}

// Cube maps: the PCF-family taps cross face edges. A tap moves the lookup
// direction within the plane perpendicular to it (the tangent frame of the
// light-to-receiver direction); a step along s or t is the receiver face's
// texel step (2/resolution in face coordinates at the receiver's axial
// distance) projected onto that plane, i.e. to first order the texel's own
// angular footprint, so taps stay a texel apart where the face has them.
// GL picks the face of each tap's direction and, with
// GL_TEXTURE_CUBE_MAP_SEAMLESS (raster/passes/lighting_pass.cpp), filters
// across its edges, so a kernel is a function of the direction alone: where
// faces meet, their projected steps are the same vectors (swapped or
// negated) and so is the footprint. The offsets used before lay in the
// receiver face's own plane, squeezed on the far side of an edge and
// different for the two faces that meet there. Isotropic steps of a whole
// texel_world were tried: 1.4 texels apart across an edge, they shadowed the
// receiver (3×3 PCF, slope bias: visibility 0.87 on lit floor).
ShadowCoord shadow_prepare_taps(ShadowParams s, ShadowCoord c) {
  c.tap_s = vec3(0.0);
  c.tap_t = vec3(0.0);
  c.plane = vec3(0.0);
  c.depth_map = vec2(0.0);
  c.plane_bias = 0.0;
  if (c.kind != DUO_SHADOW_CUBE) return c;
  vec3 u = normalize(c.dir);
  c.tap_s = c.s_step - dot(c.s_step, u) * u;
  c.tap_t = c.t_step - dot(c.t_step, u) * u;
  if (DUO_SHADOW_BIAS_PLANE && c.gradient != vec2(0.0)) {
    // Every face's window depth is x + y/axial of its own axial distance;
    // on the receiver's face the plane's 1/axial is affine in (s, t), and
    // its gradient there gives the plane N·(x − eye) = 1 in 3D, so taps on
    // other faces get the plane's depth on their face.
    float n = s.near_far.x, f = s.near_far.y;
    c.depth_map = DUO_SHADOW_REVERSED_Z ? vec2(-n / (f - n), n * f / (f - n)) : vec2(f / (f - n), -n * f / (f - n));
    vec3 axis, s_dir, t_dir;
    shadow_cube_face(c.dir, axis, s_dir, t_dir);
    float axial = dot(c.dir, axis);
    vec2 beta = c.gradient * (0.5 * u_shadow_resolution) / c.depth_map.y;  // ∂(1/axial)/∂(face coordinates)
    vec2 face = vec2(dot(c.dir, s_dir), dot(c.dir, t_dir)) / axial;        // the receiver's face coordinates
    c.plane = (1.0 / axial - dot(beta, face)) * axis + beta.x * s_dir + beta.y * t_dir;
    c.plane_bias = c.depth - shadow_cube_depth(s.near_far, axial);  // the depth-range and epsilon biases
  }
  return c;
}

// The lookup direction of a cube tap `offset` texels from the receiver.
vec3 shadow_cube_tap(ShadowCoord c, vec2 offset) { return c.dir + offset.x * c.tap_s + offset.y * c.tap_t; }

// Where cube direction d lands with the receiver-plane bias: its face (the
// face's s and t directions), its position st (texels) on it, and the
// receiver plane's window depth there and gradient along s and t. On the
// receiver's own face that is its depth and gradient; on another the plane's,
// from c.plane (shadow_prepare_taps), biased as the receiver's depth is.
void shadow_cube_plane_at(ShadowCoord c, vec3 d, out vec3 axis, out vec3 s_dir, out vec3 t_dir, out vec2 st,
                          out float depth, out vec2 gradient) {
  shadow_cube_face(d, axis, s_dir, t_dir);
  float m = dot(d, axis);
  st = (vec2(dot(d, s_dir), dot(d, t_dir)) / m * 0.5 + 0.5) * u_shadow_resolution;
  vec3 receiver_axis, receiver_s, receiver_t;
  shadow_cube_face(c.dir, receiver_axis, receiver_s, receiver_t);
  if (axis == receiver_axis) {
    gradient = c.gradient;
    depth = c.depth + dot(c.gradient, st - c.st);
    return;
  }
  vec2 face = st * (2.0 / u_shadow_resolution) - 1.0;
  float inverse_axial = dot(c.plane, axis + face.x * s_dir + face.y * t_dir);
  depth = c.depth_map.x + c.depth_map.y * inverse_axial + c.plane_bias;
  gradient = c.depth_map.y * vec2(dot(c.plane, s_dir), dot(c.plane, t_dir)) * (2.0 / u_shadow_resolution);
}

// The reference depth of the tap `offset` texels from the receiver, for the
// blocker search's nearest-texel reads: shadow_reference, except on a cube
// with the receiver-plane bias, where the plane's depth on the tap's face.
float shadow_tap_reference(ShadowCoord c, vec2 offset) {
  if (c.kind != DUO_SHADOW_CUBE || c.gradient == vec2(0.0)) return shadow_reference(c, offset);
  vec3 axis, s_dir, t_dir;
  vec2 st, gradient;
  float depth;
  shadow_cube_plane_at(c, shadow_cube_tap(c, offset), axis, s_dir, t_dir, st, depth, gradient);
  return depth;
}

// Raw stored depth of the texel nearest to the receiver moved by `offset` texels.
float shadow_tap_depth(ShadowCoord c, vec2 offset) {
  if (shadow_kind_2d(c.kind)) return texture(u_shadow_maps, vec3(c.uv + offset / u_shadow_resolution, c.layer)).r;
  return texture(u_shadow_cubes, vec4(shadow_cube_tap(c, offset), c.layer)).r;
}

// The lookup direction of position st (texels) on the receiver's cube face.
// A texel centre's direction has its face's axis as the strict major
// component, so GL samples that face: the hard filter's receiver-plane tap
// (raster/shadow/filters/hard.glsl) picks its texel on the face its depth gradient belongs
// to, also where the receiver's own direction lies on an edge between faces.
vec3 shadow_face_direction(ShadowCoord c, vec2 st) { return c.face_origin + st.x * c.s_step + st.y * c.t_step; }

// Cube, receiver-plane bias: whether the texel whose centre is nearest to
// direction d lets the receiver's plane see the light, the plane's depth
// taken at that centre on that texel's face (shadow_cube_plane_at).
float shadow_cube_plane_texel(ShadowCoord c, vec3 d) {
  vec3 axis, s_dir, t_dir;
  vec2 st, gradient;
  float depth;
  shadow_cube_plane_at(c, d, axis, s_dir, t_dir, st, depth, gradient);
  vec2 centre = clamp(floor(st), vec2(0.0), vec2(u_shadow_resolution - 1.0)) + 0.5;
  vec2 face = centre * (2.0 / u_shadow_resolution) - 1.0;  // at unit axial distance: strictly on this face
  float stored = texture(u_shadow_cubes, vec4(axis + face.x * s_dir + face.y * t_dir, c.layer)).r;
  return shadow_lit(depth + dot(gradient, centre - st), stored) ? 1.0 : 0.0;
}

// A bilinear comparison at `offset` texels: the 2×2 texels nearest the tap,
// each compared and the results blended bilinearly. Without the receiver-
// plane bias this is the hardware's comparison (GL_COMPARE_REF_TO_TEXTURE,
// LINEAR; on a cube seamless, so across face edges), which compares all four
// texels with the one `reference`. With it, each texel gets the plane's depth
// at its own centre instead (a gather of the raw depths, compared and blended
// here): the four centres lie half a texel from the tap, and at grazing light
// half a texel of the plane's gradient is far more than any epsilon, so one
// reference for all four would shadow the near half of every tap. On a cube
// the 2×2 are laid out on the face the tap's direction lands on; a texel
// past its edge is the neighbour face's texel there, each compared with the
// plane's depth at its own centre on its own face (shadow_cube_plane_texel;
// `reference` is not used).
float shadow_tap_compare(ShadowCoord c, vec2 offset, float reference) {
  if (c.gradient == vec2(0.0)) {
    if (shadow_kind_2d(c.kind))
      return texture(u_shadow_maps_cmp, vec4(c.uv + offset / u_shadow_resolution, c.layer, reference));
    return texture(u_shadow_cubes_cmp, vec4(shadow_cube_tap(c, offset), c.layer), reference);
  }
  if (!shadow_kind_2d(c.kind)) {
    vec3 axis, s_dir, t_dir;
    vec2 st, gradient;
    float depth;
    shadow_cube_plane_at(c, shadow_cube_tap(c, offset), axis, s_dir, t_dir, st, depth, gradient);
    vec2 f = fract(st - 0.5);
    vec2 lower = (floor(st - 0.5) + 0.5) * (2.0 / u_shadow_resolution) - 1.0;  // face coordinates of the lower-left centre
    vec3 d00 = axis + lower.x * s_dir + lower.y * t_dir;
    vec3 ds = s_dir * (2.0 / u_shadow_resolution), dt = t_dir * (2.0 / u_shadow_resolution);
    float l00 = shadow_cube_plane_texel(c, d00), l10 = shadow_cube_plane_texel(c, d00 + ds);
    float l01 = shadow_cube_plane_texel(c, d00 + dt), l11 = shadow_cube_plane_texel(c, d00 + ds + dt);
    return mix(mix(l00, l10, f.x), mix(l01, l11, f.x), f.y);
  }
  vec2 st = c.st + offset;                 // the tap on the layer, texels
  vec2 f = fract(st - 0.5);                // bilinear weights
  vec2 base = floor(st - 0.5) + 0.5 - st;  // centre of the gather's lower-left texel, relative to the tap
  // textureGather's order: (0, 1), (1, 1), (1, 0), (0, 0) texels from the lower left.
  vec4 stored = textureGather(u_shadow_maps, vec3(st / u_shadow_resolution, c.layer));
  vec4 lit;
  lit.x = shadow_lit(reference + dot(c.gradient, base + vec2(0.0, 1.0)), stored.x) ? 1.0 : 0.0;
  lit.y = shadow_lit(reference + dot(c.gradient, base + vec2(1.0, 1.0)), stored.y) ? 1.0 : 0.0;
  lit.z = shadow_lit(reference + dot(c.gradient, base + vec2(1.0, 0.0)), stored.z) ? 1.0 : 0.0;
  lit.w = shadow_lit(reference + dot(c.gradient, base), stored.w) ? 1.0 : 0.0;
  return mix(mix(lit.w, lit.z, f.x), mix(lit.x, lit.y, f.x), f.y);
}
