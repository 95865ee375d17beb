#pragma once
// Geometry of an area light (LightType::Area): a quad given by four corners,
// wound like a `quad` shape. Its normal is the quad's Newell normal, the side a
// one-sided light emits on. Both backends also see the light as an emissive
// surface: the loader appends area_light_mesh() after the shapes (object ids
// shapes + 1, …, in the order of the lights) with an emissive material of the
// light's radiance, both named area_light_name(light).
#include <string>

#include <glm/glm.hpp>

#include "common/scene/light.h"
#include "common/scene/mesh.h"

namespace duo {

glm::vec3 area_light_centre(const Light& light);  // the corners' mean, world units
glm::vec3 area_light_normal(const Light& light);  // unit Newell normal of the corners
float area_light_area(const Light& light);        // (c0 c1 c2) + (c0 c2 c3), world units²

// "light.<name>": names the light's mesh and material (a shape name cannot
// hold '.', so it never collides with one).
std::string area_light_name(const Light& light);

// The light's quad as make_quad builds it (name area_light_name; object id
// and material left for the caller).
TriangleMesh area_light_mesh(const Light& light);

}  // namespace duo
