// The scene's material table (raster/scene_gpu.h: GpuMaterial, uploaded by
// GpuScene), indexed by the vertices' material attribute and the G-buffer's
// material word.
struct GpuMaterial {
  vec4 albedo_type;  // rgb: the albedo channel; a: DUO_MATERIAL_*
  vec4 emission;     // rgb: emitted radiance, W/(m²·sr); a: 1 = one-sided, emitting towards the vertex normals
  vec4 specular;     // phong: rgb specular reflectance, a exponent; metallic_roughness: x metallic, y roughness;
                     // emissive: z 1 = an emissive map (its value in the G-buffer)
};
layout(std430, binding = DUO_BINDING_MATERIALS) readonly buffer Materials { GpuMaterial u_materials[]; };
