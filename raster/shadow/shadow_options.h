#pragma once
// How the rasterizer renders and filters shadow maps: one named configuration,
// every field read from duo::Settings under its key (in brackets). The
// defaults written here are the settings' defaults, and they reproduce the
// renderer as it was before the configurable techniques (hard lookup,
// slope-scaled polygon offset factor 2 units 4, DEPTH_COMPONENT24, standard
// depth, no culling) bit for bit. A preset (raster/shadow/shadow_presets.h)
// replaces these defaults with an engine's; settings given explicitly win.
//
// Where a bias acts:
//   caster side, in the shadow pass: slope (glPolygonOffset, or the same
//     offset computed in the fragment shader when it must be clamped and the
//     driver lacks glPolygonOffsetClamp);
//   receiver side, in the lighting pass (raster/shaders/shadow_receiver.glsl):
//     normal_offset, then constant move the receiver's point before it is
//     projected into the map; receiver_plane tilts the compared depth along
//     the receiver's plane for each filter tap.
//
// Units used below:
//   texel        the world size of one map texel at the receiver: for
//                directional maps width/resolution of the map's rectangle; for
//                spot and cube maps the texel's footprint at the receiver's
//                depth (grows linearly with it);
//   depth range  window depth in [0, 1] of the light's map, i.e. a fraction
//                of its near-far range (nonlinear in distance for spot/cube);
//   depth step r the smallest resolvable window-depth step of the format
//                (2⁻¹⁶, 2⁻²⁴, or for float32 2^(e−23) with e the exponent of
//                the largest depth in the polygon: GL 4.5 §14.6.5).
#include <string>
#include <vector>

#include "common/util/settings.h"
#include "raster/depth_format.h"
#include "raster/shadow/cascades.h"
#include "raster/shadow/filters/shadow_filter.h"
#include "raster/shadow/techniques/shadow_technique.h"
#include "raster/shadow/vsm_options.h"

namespace duo::raster {

enum class CullMode { None, Back, Front };  // which caster faces the shadow pass discards

// How the normal offset scales with the angle θ between N and the light.
enum class NormalBiasAngle {
  Sin,          // sin θ: Holbert 2011, Filament
  OneMinusCos,  // 1 − cos θ: Unity URP, Godot
  One,          // no angle term: HDRP
};

// Where the constant and normal-offset biases act (shadow.bias_side).
enum class BiasSide { Receiver, Caster };

// A bias distance, in one of three units (see the header comment).
struct BiasLength {
  enum class Unit { World, Texels, DepthRange };
  float value = 0.0f;
  Unit unit = Unit::Texels;
  std::string to_string() const;  // "0.001 world", "1 texel", "0.005 depth"
};

// The bias methods in use, any combination (none = all false).
struct BiasMethods {
  bool constant = false;
  bool slope = false;
  bool normal_offset = false;
  bool receiver_plane = false;
  bool any() const { return constant || slope || normal_offset || receiver_plane; }
  std::string to_string() const;  // "slope+normal_offset", "none"
};

struct ShadowOptions {
  // [shadow.technique] a registered technique (raster/shadow/techniques/:
  // shadow_map, cascades, planar), which reads the settings below that it
  // uses. planar reads none of the maps' settings: given explicitly with it
  // they are an InputError; from a preset they are ignored.
  const ShadowTechniqueType* technique = &shadow_technique("shadow_map");

  // [shadow.planar_receiver] planar: the name of the shape or mesh the
  // shadows fall on; it must be planar (every vertex within 1e-4 of the
  // scene's diagonal of its plane). "" (default): the scene's planar mesh of
  // largest area (InputError when none is planar).
  std::string planar_receiver;

  // shadow.technique=lightmap (raster/shadow/techniques/lightmap.cpp): each
  // directional light's visibility baked once into a lightmap.
  struct Lightmap {
    int samples = 16;              // [shadow.lightmap_samples] directions over the sun's disc
    int map_resolution = 2048;     // [shadow.lightmap_map_resolution] texels per side of each direction's depth map
    float texels_per_unit = 0.0f;  // [shadow.lightmap_texels_per_unit] the atlas's density; 0: auto
    float bias = 1.0f;             // [shadow.lightmap_bias] depth-map texels along the normal
  } lightmap;

  // [shadow.preset] "" (none) or an engine's name: filament, unity-urp,
  // unity-hdrp, godot, unreal, falcor. Sets the defaults of every setting
  // below; settings given explicitly override them.
  std::string preset;

  // [shadow.resolution] Texels per side of each shadow map, and of each face
  // of a point light's cube (which so needs 6× the memory: 8192 → 1.5 GiB at
  // 32 bits). A power of two from 128 to 8192; checked against
  // GL_MAX_TEXTURE_SIZE / GL_MAX_CUBE_MAP_TEXTURE_SIZE and a memory budget
  // when the maps are allocated.
  int resolution = 2048;

  // [shadow.depth_format] unorm16 | unorm24 | float32: GL_DEPTH_COMPONENT16,
  // GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32F.
  DepthFormat depth_format = DepthFormat::Unorm24;

  // [shadow.reversed_z] true | false. Renders every map with
  // glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) and a projection remapped so
  // near → 1 and far → 0 (depth test GREATER, cleared to 0, polygon offset
  // negated so it still pushes away from the light). With float32 this is
  // the precise combination for perspective maps (Reed, "Depth Precision
  // Visualized", 2015); for orthographic maps and unorm formats it changes
  // little (UNORM24 and FP32 in [0.5, 1) share one spacing). The reversed projections are built directly
  // (raster/shadow/light_view.h), not remapped from the standard ones.
  bool reversed_z = false;

  // [shadow.cull] none | back | front: caster faces (counter-clockwise = front,
  // as seen from the light) the shadow pass discards. front renders only back
  // faces, the classic trick that moves the stored depth of a closed object
  // to its far side, away from its lit faces; one-sided quads then cast only
  // when the light sees their back.
  CullMode cull = CullMode::None;

  // [shadow.bias] The bias methods, a '+'-joined string ("slope+normal_offset")
  // or a JSON list (["slope", "normal_offset"]) of constant, slope,
  // normal_offset, receiver_plane; or "none". Each method's parameters follow;
  // setting a parameter of a method not in use is an InputError.
  // receiver_plane (Isidoro 2006) has no parameter: its plane comes from the
  // G-buffer normal, not from screen derivatives, and its epsilon is 2 depth
  // steps (raster/shaders/shadow_receiver.glsl says why and where it fails:
  // curved meshes, concave creases). Wide filters (pcf ≥ 5, poisson, pcss) on
  // grazing receivers need it, or they shadow their own receiver.
  BiasMethods bias = {false, true, false, false};

  // [shadow.polygon_offset_factor] slope: glPolygonOffset's factor, in
  // multiples of the caster's depth slope DZ = max(|∂z/∂x|, |∂z/∂y|) in the
  // map: it covers the depth a tilted surface gains across a texel, which is
  // what the receiver's own texel gets wrong. 2.0 is Filament's
  // polygonOffsetSlope. Any finite value.
  float polygon_offset_factor = 2.0f;

  // [shadow.polygon_offset_units] slope: glPolygonOffset's units, in depth
  // steps r. It covers what the slope term cannot: surfaces facing the light
  // squarely (DZ ≈ 0) still differ by rounding between the rasterised caster
  // depth and the receiver's depth recomputed from its G-buffer position.
  // Measured here (llvmpipe, factor 2, 2048², unorm24): 0 leaves acne on the
  // ground under a point light's cube face, 0.5 is the least that renders
  // every test scene and the Cornell box clean, so 4.0 keeps an 8× margin at
  // the cost of 4·2⁻²⁴ ≈ 2.4e-7 of the range (0.0002 mm of the Cornell box's
  // ~670 mm). Any finite value.
  float polygon_offset_units = 4.0f;

  // [shadow.slope_bias_clamp] slope: the largest offset the slope bias may
  // add (glPolygonOffsetClamp's clamp, GL 4.6 / ARB_polygon_offset_clamp);
  // 0 = no clamp. factor·DZ grows like tan θ towards grazing light, and the
  // clamp keeps it from detaching shadows (peter-panning). A number is in
  // depth-range units, below 1; "N texels" is N texels of world distance
  // along the light's axis, converted for each orthographic map (directional
  // lights, each cascade its own) to N·texel/(far − near): with factor F,
  // "F texels" caps the slope term at what a 45° caster gets, as Unreal's
  // tan θ ≤ 1 does. Perspective maps (spot, cube), where depth is not linear
  // in distance, are left unclamped by a texel clamp, as Unreal's CSM clamp
  // leaves its other lights. ≥ 0.
  BiasLength slope_bias_clamp = {0.0f, BiasLength::Unit::DepthRange};
  bool slope_clamped() const { return bias.slope && slope_bias_clamp.value > 0.0f; }

  // [shadow.slope_bias_in_shader] slope: true computes factor·DZ + units·r
  // (clamped) in the shadow pass's fragment shader from the depth's screen
  // derivatives and writes gl_FragDepth, instead of glPolygonOffset(Clamp).
  // Used anyway when a clamp is asked for and the driver lacks
  // glPolygonOffsetClamp.
  bool slope_bias_in_shader = false;

  // [shadow.constant_bias] constant: how far the receiver moves towards the
  // light before its lookup: a number (world units) or a string with a unit,
  // "0.5 texels" / "0.5texel" (texel world size at the receiver, see above) or
  // "0.005 depth" (depth-range units, subtracted from the compared depth).
  // Equivalent to pushing the caster away by as much. ≥ 0. A texel's own
  // depth error is ½·tan θ texels at light angle θ, so the default 1 texel
  // covers θ up to ~63°.
  BiasLength constant_bias = {1.0f, BiasLength::Unit::Texels};

  // [shadow.normal_bias] normal_offset: k in texels (Holbert, "Saying goodbye
  // to shadow acne", GDC 2011): the receiver moves along its normal N by
  // k·texel·s(θ) before its lookup, s from shadow.normal_bias_angle. ≥ 0.
  float normal_bias = 1.0f;

  // [shadow.normal_bias_angle] normal_offset: sin | 1-cos | 1, s(θ) above.
  NormalBiasAngle normal_bias_angle = NormalBiasAngle::Sin;

  // [shadow.bias_side] constant or normal_offset: receiver | caster, where
  // those two act. receiver: the lighting pass moves the receiver's point
  // (raster/shaders/shadow_receiver.glsl). caster: the shadow pass moves each
  // caster vertex instead (raster/shaders/shadow_vs.glsl), away from the
  // light by the constant bias and inwards along its normal N by
  // k·texel·s(θ), as Unity URP's ApplyShadowBias does; "texel" is then the
  // map texel's world size at the vertex. The depth comparison sees the same
  // distance either way, but casters moved inwards shrink, so thin casters
  // lose their shadows first, which a receiver offset does not reproduce. A
  // constant bias in depth units has no caster-side form and is refused.
  BiasSide bias_side = BiasSide::Receiver;
  bool receiver_moves() const { return bias_side == BiasSide::Receiver; }

  // [shadow.filter] a registered filter (raster/shadow/filters/; `duorender
  // settings` lists them with their settings). Every filter writes
  // visibility.<light> in [0, 1]. Moment filters (vsm, evsm, msm) render
  // moment maps (raster/passes/moment_pass.h) instead of depth maps: their
  // settings are `vsm` below, and the depth map's settings (shadow.depth_format,
  // reversed_z, cull, bias and the bias parameters) do not apply to them:
  // given explicitly with a moment filter they are an InputError; from a
  // preset they are ignored. Point and area lights (cube maps) are rejected
  // with moment filters.
  const ShadowFilterType* filter = &shadow_filter("hard");
  bool moments() const { return filter->moments(); }

  // The values of the filter's own settings (ShadowFilterType::settings):
  // shadow.pcf_size, shadow.poisson_samples, … as read. A preset's may name
  // other filters' settings too; read() keeps the chosen filter's only.
  FilterValues filter_values;

  // [shadow.moments_format, shadow.vsm_blur, shadow.vsm_mipmaps,
  // shadow.vsm_min_variance, shadow.vsm_bleed_reduction, shadow.evsm_exponents]
  // moment filters: raster/shadow/vsm_options.h. Read only with those
  // filters (given with another filter: InputError).
  VsmOptions vsm;

  // [shadow.cascades, shadow.cascade_lambda, shadow.cascade_fit,
  // shadow.cascade_snap, shadow.cascade_blend] Cascaded shadow maps
  // (raster/shadow/cascades.h): directional lights only; spot, point and area
  // lights keep their single map whatever shadow.cascades says. With
  // cascades > 1 (the cascades technique, which shadow_map hands over to
  // when a preset or shadow.cascades asks for more than one) each
  // directional light renders `count` maps, each at
  // shadow.resolution², fitted to slices of the camera's frustum. Not with
  // moment filters (InputError) nor the planar technique.
  CascadeOptions cascades;

  // Reads the settings above (shadow.preset first, then the technique's);
  // throws InputError naming the setting for a value out of range, an
  // unknown name, or a parameter of a technique, method or filter not in use.
  static ShadowOptions read(Settings& settings);
  // shadow.technique and shadow.preset, then each technique's settings (the
  // filters' are their own: ShadowFilterType).
  static std::vector<SettingGroup> setting_groups();

  // Every field that matters for the configuration, for reports:
  // "filter hard, bias slope (polygon offset factor 2 units 4), unorm24, standard z, cull none, 2048²".
  std::string to_string() const;
};

std::string to_string(DepthFormat format);
std::string to_string(CullMode cull);
std::string to_string(NormalBiasAngle angle);
std::string to_string(BiasSide side);
int shader_code(NormalBiasAngle angle);  // its DUO_NORMAL_BIAS_* (raster/shaders/shadow_shared.glsl)

}  // namespace duo::raster
