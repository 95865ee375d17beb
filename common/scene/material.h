#pragma once
// Materials of the scene format (linear-light RGB).
#include <string>

#include <glm/glm.hpp>

#include "common/scene/texture.h"

namespace duo {

enum class MaterialType { Diffuse, Mirror, Emissive, Phong, MetallicRoughness };

// A material's parameters at one surface point: its factors, with its texture
// maps applied there (common/shading/shading.glsl: textured_material).
struct SurfaceMaterial {
  MaterialType type = MaterialType::Diffuse;
  glm::vec3 albedo{0.0f};       // diffuse: Lambertian reflectance in [0, 1]; metallic_roughness: base colour in [0, 1]
  glm::vec3 reflectance{0.0f};  // mirror: specular reflectance in [0, 1]
  glm::vec3 radiance{0.0f};     // emissive: emitted radiance, W/(m²·sr)
  // phong: normalized, energy-conserving Blinn-Phong, albedo (above) as its
  // diffuse part; albedo + specular <= 1 per channel.
  glm::vec3 specular{0.0f};     // phong: specular reflectance in [0, 1]
  float exponent = 0.0f;        // phong: Blinn-Phong exponent, > 0
  // metallic_roughness: glTF 2.0's BRDF (common/shading/shading.glsl), albedo
  // (above) as its base colour.
  float metallic = 0.0f;        // metallic_roughness: in [0, 1]; 0 dielectric (F0 = 0.04), 1 metal (F0 = base colour)
  float roughness = 1.0f;       // metallic_roughness: perceptual roughness in [0, 1]; GGX α = roughness²
};

struct Material : SurfaceMaterial {
  std::string name;
  // Texture maps over the mesh's uvs (glTF 2.0 §3.9), each multiplying its
  // factor above where one applies.
  TextureMap base_color_map;          // diffuse, phong, metallic_roughness: sRGB rgb × albedo
  TextureMap metallic_roughness_map;  // metallic_roughness: linear; b × metallic, g × roughness
  TextureMap normal_map;              // diffuse, phong, metallic_roughness: tangent-space normal, linear, × scale in x, y
  TextureMap occlusion_map;           // metallic_roughness: linear r, 1 + strength·(r − 1) on the ambient term (raster)
  TextureMap emissive_map;            // emissive: sRGB rgb × radiance (its light: common/scene/area_light.h)

  bool textured() const {
    return base_color_map || metallic_roughness_map || normal_map || occlusion_map || emissive_map;
  }
};

}  // namespace duo
