// Constants the rasterizer's C++ and its shaders share, written once and
// compiled twice: prepended to the GLSL stages, and included into C++ by
// raster/shaders/raster_shared.h (the same trick as common/shading/shading.glsl).
// Keep to plain `const int` declarations.

// Vertex attributes of the scene's single vertex buffer (raster/scene_gpu.h).
const int DUO_ATTRIBUTE_POSITION = 0;   // vec3, world units
const int DUO_ATTRIBUTE_NORMAL = 1;     // vec3, unit shading normal
const int DUO_ATTRIBUTE_OBJECT_ID = 2;  // uint, TriangleMesh::object_id
const int DUO_ATTRIBUTE_MATERIAL = 3;   // uint, index into the material buffer
const int DUO_ATTRIBUTE_UV = 4;         // vec2, texture coordinate (TriangleMesh::uvs; 0 without)
const int DUO_ATTRIBUTE_TANGENT = 5;    // vec4, xyz tangent, w handedness (TriangleMesh::tangents; 0 without)

// Shader storage binding of the material table (GpuMaterial[]).
const int DUO_BINDING_MATERIALS = 0;

// G-buffer attachments, in draw-buffer order (raster/passes/gbuffer_pass.h).
// What a material holds is not stored per pixel: the lighting pass reads it
// from the material buffer by the index the ids attachment keeps.
const int DUO_GBUFFER_POSITION = 0;   // RGBA32F: world position, distance to the camera (0: background)
const int DUO_GBUFFER_NORMAL = 1;     // RGBA32F: unit shading normal facing the camera, a the occlusion map's value (1: none;
                                      // an emitter: its emissive map's b)
const int DUO_GBUFFER_ALBEDO = 2;     // RGBA32F: albedo channel (diffuse albedo, mirror reflectance), DUO_MATERIAL_*
const int DUO_GBUFFER_OBJECT_ID = 3;  // RG32UI: r the object id (0: background), g the material word; RGBA32UI when
                                      // the scene has metallic-roughness or emissive maps (GpuScene::surface_words): b and a the
                                      // metallic-roughness's metallic and roughness at the texel (float bits; an
                                      // emitter: its emissive map's r and g)
const int DUO_GBUFFER_COUNT = 4;
// The material word: the index into the material buffer, plus this bit
// where a one-sided emitter is seen from behind (it is dark there).
const int DUO_MATERIAL_DARK_BACK = 1073741824;  // 2^30

// Texture units: the one table of every pass's units, each with one meaning
// in every pass. A sampler's binding must be below
// GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS (GL 4.5 §7.10; at least 80), which
// RenderDevice checks against DUO_UNIT_COUNT at start-up; how many one stage
// reads at once (at most GL_MAX_TEXTURE_IMAGE_UNITS, at least 16; the lighting
// pass reads 13) the linker checks.
// The image-based lighting of metallic-roughness surfaces (raster/ibl/ibl_technique.h).
const int DUO_IBL_MEAN = 0;       // the environment's mean radiance for diffuse and specular
const int DUO_IBL_SPLIT_SUM = 1;  // the prefiltered cube (specular) and SH9 irradiance (diffuse)

// A material's texture maps (common/scene/material.h) as the G-buffer pass binds
// them, each a bit of u_maps and a unit after DUO_UNIT_MAPS.
const int DUO_MAP_BASE_COLOR = 0;          // sRGB
const int DUO_MAP_METALLIC_ROUGHNESS = 1;  // linear: b metallic, g roughness
const int DUO_MAP_NORMAL = 2;              // linear: tangent-space normal
const int DUO_MAP_OCCLUSION = 3;           // linear: r
const int DUO_MAP_EMISSIVE = 4;            // sRGB
const int DUO_MAP_COUNT = 5;

const int DUO_UNIT_GBUFFER = 0;              // 0-3, + DUO_GBUFFER_*; 4: the msaa unpack's depth
const int DUO_UNIT_SHADOW_2D = 6;            // sampler2DArray: one layer per directional or spot light
const int DUO_UNIT_SHADOW_CUBE = 7;          // samplerCubeArray: one cube per point or area light (and wide spot)
const int DUO_UNIT_ENVIRONMENT = 8;          // sampler2D: the equirect map (RGB32F, bilinear, repeat in u, clamp in v)
const int DUO_UNIT_RESOLVE_BEAUTY = 9;       // resolve pass (aa > 1): the lighting pass's beauty
const int DUO_UNIT_RESOLVE_VISIBILITY = 10;  // resolve pass: 10 and 11, lights 0-3 and 4-7
const int DUO_UNIT_SHADOW_2D_COMPARE = 12;   // sampler2DArrayShadow: the 2D maps through the comparison sampler
const int DUO_UNIT_SHADOW_CUBE_COMPARE = 13; // samplerCubeArrayShadow
const int DUO_UNIT_MOMENT_MAPS = 14;         // sampler2DArray: the moment filters' maps, bilinear
const int DUO_UNIT_MOMENT_BLUR = 15;         // the moment pass's blur source
const int DUO_UNIT_AMBIENT_OCCLUSION = 16;   // sampler2D: R32F at the G-buffer's size (raster/ao/ao_options.h)
const int DUO_UNIT_REFLECTION = 17;          // sampler2D: RGBA32F mirror radiance at the G-buffer's size
const int DUO_UNIT_REFLECTION_CUBE = 18;     // samplerCube: the environment's or a probe's cube (reflection_apply_fs)
const int DUO_UNIT_AO_SOURCE = 19;           // screen-space AO blur: the raw or half-blurred estimate, R32F
const int DUO_UNIT_AO_BAKE_MAPS = 20;        // AO bake: sampler2DArray, the batch's depth maps
const int DUO_UNIT_AO_BAKE_SUMS = 21;        // AO bake: sampler2D RGBA32F, (Σ V·cos, Σ cos, batches, 0) per bake point
const int DUO_UNIT_AO_BAKE_LIGHTMAP = 22;    // AO bake: sampler2D R32F, the dilated lightmap, bilinear
const int DUO_UNIT_DFG = 23;                 // sampler2D: RGB32F, the environment-BRDF table (common/shading/dfg_table.h), bilinear
const int DUO_UNIT_IBL_CUBE = 24;            // samplerCube: RGB32F, the split-sum's prefiltered environment, a roughness per mip
const int DUO_UNIT_MAPS = 25;                // sampler2D: the drawn material's texture maps, + DUO_MAP_*; then
                                             // the same without anisotropy, + DUO_MAP_COUNT + DUO_MAP_*
const int DUO_UNIT_COUNT = 35;               // one past the highest unit

// Outputs of the resolve pass, in draw-buffer order: the image-size targets
// readback copies (raster/passes/readback.h), each the block mean of its
// supersampled source except the object id, the block's top-left sample.
const int DUO_RESOLVED_BEAUTY = 0;      // RGBA32F
const int DUO_RESOLVED_POSITION = 1;    // RGBA32F: as DUO_GBUFFER_POSITION (a: distance to the camera)
const int DUO_RESOLVED_NORMAL = 2;      // RGBA32F
const int DUO_RESOLVED_ALBEDO = 3;      // RGBA32F
const int DUO_RESOLVED_OBJECT_ID = 4;   // RG32UI: the id, and how many of the block's samples see geometry
const int DUO_RESOLVED_VISIBILITY = 5;  // RGBA32F: 5 and 6, as the lighting pass's visibility targets

// Environment kinds the lighting pass evaluates (common/scene/environment.h).
const int DUO_ENVIRONMENT_CONSTANT = 0;
const int DUO_ENVIRONMENT_EQUIRECT = 1;
const int DUO_ENVIRONMENT_SKY = 2;

// How a light's shadow map is stored (raster/shadow/light_view.h).
const int DUO_SHADOW_NONE = 0;  // no map: every point is visible (no geometry to cast)
const int DUO_SHADOW_2D = 1;    // a layer of the 2D array, projected by the light's matrix
const int DUO_SHADOW_CUBE = 2;  // a cube of the cube array, looked up by direction from the light

// Visibility outputs of the lighting pass: four lights per RGBA32F target.
const int DUO_VISIBILITY_PER_TARGET = 4;
