// Disk taps, shared by the poisson and pcss filters (raster/shadow/filters/):
// n hardware-compared taps spread over a disk of a given radius (texels)
// around the receiver, the disk rotated per pixel so the
// pattern's banding becomes noise (the "rotated Poisson disk" of Isidoro,
// GDC 2006). The disk is DUO_POISSON_DISK's first n points: Mitchell's best-
// candidate sequence ("Spectrally optimal sampling for distribution ray
// tracing", SIGGRAPH 1991) in the unit disk, where point i is, of 10·(i+1)
// uniform candidates (Python random.Random(1991), rejection from the square),
// the one farthest from the points before it; so every prefix is itself a
// well-spread Poisson-disk set and shadow.poisson_samples may be any n.

uniform int u_shadow_poisson_samples;  // n, 1 … DUO_POISSON_MAX_SAMPLES

const vec2 DUO_POISSON_DISK[DUO_POISSON_MAX_SAMPLES] = vec2[](
  vec2(0.140698, -0.275254), vec2(0.152770, 0.978236), vec2(-0.798232, 0.552660), vec2(-0.887956, -0.365190),
  vec2(0.930862, 0.364393), vec2(-0.233229, -0.957920), vec2(0.870791, -0.438456), vec2(0.023782, 0.352187),
  vec2(0.319598, -0.798198), vec2(-0.443538, 0.054942), vec2(0.507884, 0.614154), vec2(-0.384082, 0.792714),
  vec2(-0.376435, -0.462318), vec2(-0.972451, 0.147352), vec2(0.569454, -0.001134), vec2(-0.609006, -0.779245),
  vec2(-0.069951, -0.009659), vec2(0.935465, -0.044959), vec2(0.506370, -0.402201), vec2(-0.384279, 0.443444),
  vec2(0.354875, 0.275172), vec2(0.661716, -0.723358), vec2(-0.050050, -0.655847), vec2(0.062602, 0.665878),
  vec2(-0.730140, -0.097362), vec2(-0.663395, 0.264375), vec2(0.644765, 0.268740), vec2(-0.246976, -0.228282),
  vec2(-0.147265, 0.958444), vec2(-0.197011, 0.213565), vec2(0.086794, -0.948924), vec2(-0.633306, -0.500265),
  vec2(0.207861, -0.555586), vec2(0.302541, -0.043836), vec2(0.398261, 0.914755), vec2(-0.314985, -0.720177),
  vec2(0.721089, -0.217893), vec2(-0.505375, -0.213689), vec2(-0.988966, -0.114062), vec2(-0.178717, 0.580015),
  vec2(0.780769, 0.552852), vec2(-0.129821, -0.432957), vec2(0.273612, 0.535433), vec2(-0.585332, 0.667917),
  vec2(0.108913, 0.146382), vec2(0.855199, 0.152337), vec2(0.423052, -0.624184), vec2(0.245573, 0.768642),
  vec2(0.513237, -0.857510), vec2(-0.862295, 0.330315), vec2(0.338244, -0.247338), vec2(0.658360, 0.750912),
  vec2(-0.098368, 0.771260), vec2(0.966067, -0.237396), vec2(-0.594341, 0.451850), vec2(-0.456416, 0.254672),
  vec2(0.684472, -0.472712), vec2(-0.825299, -0.553051), vec2(-0.054397, -0.239748), vec2(0.131443, -0.739731),
  vec2(0.516047, 0.413255), vec2(-0.716482, -0.288432), vec2(-0.071629, -0.854701), vec2(-0.482354, -0.640987)
);

// The per-pixel rotation: interleaved gradient noise of the pixel (Jimenez,
// "Next Generation Post Processing in Call of Duty: Advanced Warfare",
// SIGGRAPH 2014) as an angle, so the image does not depend on anything but
// the pixel.
mat2 shadow_disk_rotation() {
  float angle = 6.28318531 * fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
  float c = cos(angle), s = sin(angle);
  return mat2(c, s, -s, c);
}

// The mean of n compared taps over a disk of `radius` texels (on a cube, in
// the plane perpendicular to the lookup direction, across face edges; c
// prepared by shadow_prepare_taps).
float shadow_disk_pcf(ShadowCoord c, float radius, mat2 rotation) {
  float sum = 0.0;
  for (int i = 0; i < u_shadow_poisson_samples; ++i) {
    vec2 offset = rotation * DUO_POISSON_DISK[i] * radius;
    sum += shadow_tap_compare(c, offset, shadow_reference(c, offset));
  }
  return sum / float(u_shadow_poisson_samples);
}
