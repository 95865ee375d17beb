// Poisson-disk PCF (the rotated Poisson disk of Isidoro, GDC 2006): the disk
// taps of shadow_disk.glsl over a fixed radius.

uniform float u_shadow_filter_radius;  // disk radius, texels

float shadow_filter(ShadowParams s, ShadowCoord c) {
  return shadow_disk_pcf(shadow_prepare_taps(s, c), u_shadow_filter_radius, shadow_disk_rotation());
}
