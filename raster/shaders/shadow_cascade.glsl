// Cascade selection for cascaded shadow maps (raster/shadow/cascades.h),
// written once and compiled twice: prepended to the lighting pass's GLSL and
// included into C++ by raster/shadow/cascades.h, so the cascade a shader reads
// is the one the tests check. The common subset of shading.glsl applies: f
// suffixes, by-value parameters, DUO_SHARED functions.
//
// View depth is the distance along the camera's forward axis,
// dot(p − camera position, forward), world units. cascade_far holds the far
// split of cascades 0 … 3 (entries past `count` are ignored); cascade i covers
// view depths [far of i − 1 (first_near for i = 0), far of i).

const int DUO_MAX_CASCADES = 4;

// The cascade a point at view depth `depth` reads: the first whose far split
// lies beyond it. Depths before the first split read cascade 0, depths past
// the last read the last cascade (their lookups fall outside its map, lit).
// A depth exactly at a split belongs to the farther cascade.
DUO_SHARED int cascade_index(vec4 cascade_far, int count, float depth) {
  int index = 0;
  for (int i = 0; i < count - 1; ++i)
    if (depth >= cascade_far[i]) index = i + 1;
  return index;
}

// How much of cascade index + 1 to blend in at `depth`: 0 until the last
// `band` fraction of the cascade's depth extent, then rising linearly to 1 at
// its far split, where the next cascade takes over alone — so visibility is
// continuous across the split. 0 in the last cascade and when band is 0.
DUO_SHARED float cascade_blend_weight(vec4 cascade_far, float first_near, int count, float band, float depth) {
  int i = cascade_index(cascade_far, count, depth);
  if (i >= count - 1 || band <= 0.0f) return 0.0f;
  float begin = i == 0 ? first_near : cascade_far[i - 1];
  float end = cascade_far[i];
  float width = band * (end - begin);
  return clamp((depth - (end - width)) / width, 0.0f, 1.0f);
}
