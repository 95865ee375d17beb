// Engine presets. Each function starts from duorender's defaults and sets
// what the engine's sources give as its default, converted to duorender's units (see
// raster/shadow/shadow_options.h: texel = world size of a map texel at the
// receiver, depth = fraction of the map's depth range, depth step r). What
// those defaults do not give keeps duorender's default, and the note says so. Where an engine moves
// the caster's vertices in the shadow pass rather than the receiver (Unity
// URP), the preset does too (shadow.bias_side=caster): a caster moved inwards
// along its normal shrinks its silhouette, which a receiver offset would not.
#include "raster/shadow/shadow_presets.h"

#include <array>

namespace duo::raster {
namespace {

using Unit = BiasLength::Unit;

// Filament ShadowOptions (filament/include/filament/LightManager.h).
ShadowOptions filament() {
  ShadowOptions o;
  o.resolution = 1024;  // mapSize 1024
  o.bias = {.constant = true, .slope = true, .normal_offset = true, .receiver_plane = false};
  // constantBias 0.001 "in world units (e.g. meters) by which shadows are
  // moved away from the light": the same number in scene units, so it is
  // 1 mm only in a scene modelled in metres.
  o.constant_bias = {0.001f, Unit::World};
  // polygonOffsetSlope 2.0 and polygonOffsetConstant 0.5 go to
  // glPolygonOffset(slope, constant) unchanged: the same factor and units.
  o.polygon_offset_factor = 2.0f;
  o.polygon_offset_units = 0.5f;
  // normalBias 1.0 scales "the maximum sampling error", the texel's world
  // size, and the receiver moves along N by normalBias·texel·sin θ
  // (computeLightSpacePosition in shaders/src/shadowing.fs): Holbert's form.
  o.normal_bias = 1.0f;
  o.normal_bias_angle = NormalBiasAngle::Sin;
  // ShadowType::PCF with SHADOW_SAMPLING_PCF_LOW: 3×3 taps of hardware
  // comparison (a 4×4-texel footprint), as shadow.pcf_size=3 does.
  o.filter = &shadow_filter("pcf");
  o.filter_values.set("shadow.pcf_size", 3);
  return o;
}

// Unity URP (ShadowUtils.GetShadowBias, Shadows.hlsl ApplyShadowBias).
ShadowOptions unity_urp() {
  ShadowOptions o;
  o.bias = {.constant = true, .slope = false, .normal_offset = true, .receiver_plane = false};
  // URP's depth bias 1 and normal bias 1 are in texels: GetShadowBias
  // multiplies them by the texel's world size (frustum size / resolution),
  // and with soft shadows (on in URP's default asset) by the 5×5 kernel's
  // radius 2.5. The caster moves by p += L·depthBias (along the light's
  // rays, away from it) and p += N·(1 − saturate(N·L))·normalBias (inwards:
  // the bias is negative), in the shadow pass's vertex stage, as
  // shadow.bias_side=caster does.
  constexpr float kSoftKernelRadius = 2.5f;
  o.constant_bias = {1.0f * kSoftKernelRadius, Unit::Texels};
  o.normal_bias = 1.0f * kSoftKernelRadius;
  o.normal_bias_angle = NormalBiasAngle::OneMinusCos;
  o.bias_side = BiasSide::Caster;
  // URP soft shadows on desktop: a 5×5 tent of bilinear comparisons,
  // approximated by 5×5 hardware-compared taps.
  o.filter = &shadow_filter("pcf");
  o.filter_values.set("shadow.pcf_size", 5);
  return o;
}

// Unity HDRP (HDAdditionalLightData defaults).
ShadowOptions unity_hdrp() {
  ShadowOptions o;
  o.bias = {.constant = false, .slope = true, .normal_offset = true, .receiver_plane = false};
  // slopeBias 0.5 is the rasteriser's slope-scaled depth bias of the shadow
  // pass, glPolygonOffset's factor; its constant units are not in §4 and keep
  // duorender's 4 depth steps.
  o.polygon_offset_factor = 0.5f;
  // normalBias 0.75 in texels of world size, applied to the receiver along N
  // with no angle term (HDRP's EvalShadow_NormalBias).
  o.normal_bias = 0.75f;
  o.normal_bias_angle = NormalBiasAngle::One;
  // HDRP's default filtering quality (Medium) filters with a 5×5 PCF tent,
  // approximated by 5×5 hardware-compared taps.
  o.filter = &shadow_filter("pcf");
  o.filter_values.set("shadow.pcf_size", 5);
  return o;
}

// Godot 4 Light3D (servers/rendering/renderer_rd/storage_rd/light_storage.cpp).
ShadowOptions godot() {
  ShadowOptions o;
  o.bias = {.constant = true, .slope = false, .normal_offset = true, .receiver_plane = false};
  // shadow_bias 0.1: for a directional split Godot stores bias/100 times the
  // split's bias scale and the blur, an offset of the light-space depth, so
  // 0.1/100 · 1.0 = 0.001 of the map's depth range (the bias scale taken as 1:
  // one split over the whole scene).
  constexpr float kBlur = 1.0f;  // shadow_blur
  o.constant_bias = {0.1f / 100.0f * kBlur, Unit::DepthRange};
  // shadow_normal_bias 2.0 times the split's texel world size, along N
  // scaled by 1 − N·L.
  o.normal_bias = 2.0f;
  o.normal_bias_angle = NormalBiasAngle::OneMinusCos;
  // Godot's default soft-shadow quality (Soft Low) takes a rotated disk of
  // taps, its radius the blur times the quality's radius: approximated by 8
  // Poisson taps over 1.5 texels times the blur.
  o.filter = &shadow_filter("poisson");
  o.filter_values.set("shadow.poisson_samples", 8);
  o.filter_values.set("shadow.filter_radius", 1.5f * kBlur);
  // Directional shadow mode PARALLEL_4_SPLITS with splits 0.1/0.2/0.5 of the
  // shadow distance: 4 cascades. duorender has no explicit split fractions,
  // so the splits are the practical scheme's with λ = 0.6, which, when the
  // depth range starts at far/1000 (the cascades' near floor), puts the first
  // two at 0.10/0.22 of the range and the third at 0.41 instead of 0.5 (no
  // single λ fits all three: 0.55 minimises the squared error, 0.12/0.24/0.44). Scenes whose
  // geometry starts farther from the camera get somewhat different fractions.
  o.cascades.count = 4;
  o.cascades.lambda = 0.6f;
  return o;
}

// Unreal Engine CSM console variables (ShadowRendering.cpp, UpdateShaderDepthBias).
ShadowOptions unreal() {
  ShadowOptions o;
  o.resolution = 2048;  // r.Shadow.MaxCSMResolution
  o.bias = {.constant = true, .slope = true, .normal_offset = false, .receiver_plane = false};
  // r.Shadow.CSMDepthBias 10 is divided by the cascade's depth range and,
  // with the default CascadeBiasDistribution 1, multiplied by its texel world
  // size, then by the light's Shadow Bias 0.5: an offset of 10·0.5 = 5 texels
  // of world size.
  constexpr float kUserShadowBias = 0.5f, kUserSlopeBias = 0.5f;
  o.constant_bias = {10.0f * kUserShadowBias, Unit::Texels};
  // r.Shadow.CSMSlopeScaleDepthBias 3 times the depth bias (5 texels) times
  // the light's Shadow Slope Bias 0.5, times tan θ: 7.5 texels·tan θ, which is
  // what glPolygonOffset's factor gives for an orthographic map (DZ per texel
  // = texel·tan θ / depth range), so factor 7.5 and no constant units.
  // Unreal clamps tan θ at r.Shadow.ShadowMaxSlopeScaleDepthBias 1: the
  // slope term stops at what a 45° caster gets, 7.5 texels of depth, which
  // shadow.slope_bias_clamp="7.5 texels" converts for each map.
  o.polygon_offset_factor = 3.0f * 10.0f * kUserShadowBias * kUserSlopeBias;
  o.polygon_offset_units = 0.0f;
  o.slope_bias_clamp = {o.polygon_offset_factor, Unit::Texels};
  // r.Shadow.CSMReceiverBias 0.9 sets the soft transition of Unreal's depth
  // comparison, which duorender does not model. ShadowQuality 5 filters with
  // a wide PCF kernel: approximated by 5×5 hardware-compared taps.
  o.filter = &shadow_filter("pcf");
  o.filter_values.set("shadow.pcf_size", 5);
  return o;
}

// Falcor's CSM render pass (CSM.cpp defaults).
ShadowOptions falcor() {
  ShadowOptions o;
  o.resolution = 2048;  // map 2048²
  o.bias = {.constant = true, .slope = false, .normal_offset = false, .receiver_plane = false};
  // depthBias 0.005 is subtracted from the light-space depth in [0, 1]:
  // depth-range units.
  o.constant_bias = {0.005f, Unit::DepthRange};
  // Falcor's CSM filters with EVSM, exponents (5.54, 3.0) (its CSM pass's defaults):
  // VsmOptions' defaults are those exponents, in rgba32f (5.54 is also the
  // half-float limit, so nothing is clamped). Moment maps take no depth bias,
  // so the depthBias above shows only with --set shadow.filter=pcf, as does
  // its PCF kernel 5. Point and area lights then fail (no cube moment maps):
  // Falcor's CSM pass shadows directional lights only.
  o.filter = &shadow_filter("evsm");
  o.filter_values.set("shadow.pcf_size", 5);
  return o;
}

const std::array<ShadowPreset, 6> kPresets = {{
    {"filament",
     "Filament defaults: 1024², PCF_LOW as 3x3 compared taps, constant 0.001 world, polygon offset 2/0.5, normal "
     "bias 1 texel x sin; one map (cascades 1); depth format, reversed-Z and culling not taken: duorender's "
     "defaults kept",
     filament},
    {"unity-urp",
     "Unity URP defaults with soft shadows: depth and normal bias 1 texel each x 2.5 (the 5x5 kernel), normal "
     "x (1 - N.L), both on the caster as URP applies them; 5x5 tent "
     "as 5x5 compared taps; URP's cascade count is not taken: one map (cascades 1)",
     unity_urp},
    {"unity-hdrp",
     "Unity HDRP defaults: slope bias 0.5 as polygon offset factor (units: duorender's 4), normal bias 0.75 "
     "texel without angle term, 5x5 PCF tent as 5x5 compared taps; HDRP's cascade count is not "
     "taken: one map (cascades 1)",
     unity_hdrp},
    {"godot",
     "Godot 4 defaults: bias 0.1/100 of the depth range, normal bias 2 texels x (1 - N.L), blur 1 as 8 Poisson "
     "taps over 1.5 texels (Soft Low); PARALLEL_4_SPLITS as 4 cascades with lambda 0.6 (splits 0.10/0.22/0.41 of "
     "the depth range at near = far/1000 for Godot's 0.1/0.2/0.5; no explicit split fractions)",
     godot},
    {"unreal",
     "Unreal CSM defaults: depth bias 10 x 0.5 = 5 texels, slope 3 x 5 x 0.5 = polygon offset factor 7.5 "
     "clamped at tan 45 degrees (7.5 texels), receiver bias 0.9 not modelled, wide PCF as 5x5 compared taps; the "
     "cascade count is not taken: one map (cascades 1; try --set shadow.cascades=4)",
     unreal},
    {"falcor",
     "Falcor CSM defaults: 2048², EVSM with exponents 5.54, 3.0 (rgba32f, 5-texel blur, no depth bias; "
     "directional and spot lights only); with --set shadow.filter=pcf its depth bias 0.005 of the depth range "
     "and PCF kernel 5 as 5x5 compared taps; cascaded moment maps are not implemented: one map over the scene",
     falcor},
}};

}  // namespace

std::span<const ShadowPreset> shadow_presets() { return kPresets; }

const ShadowPreset* find_shadow_preset(std::string_view name) {
  for (const ShadowPreset& p : kPresets)
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace duo::raster
