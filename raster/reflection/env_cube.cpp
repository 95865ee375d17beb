#include "raster/reflection/env_cube.h"

#include <algorithm>
#include <cmath>

#include "common/scene/environment.h"

namespace duo::raster {
namespace {

constexpr double kPi = 3.14159265358979323846;

// ∫∫ dA/(1 + x² + y²)^{3/2} from (0, 0) to (x, y): the solid angle of a face-plane rectangle's corner.
double corner_area(double x, double y) { return std::atan2(x * y, std::sqrt(x * x + y * y + 1.0)); }

// An equirect map's constant texel (no filtering) seen along d.
glm::vec3 equirect_nearest(const Environment& environment, glm::vec3 d) {
  const Image& map = *environment.equirect;
  const glm::vec2 uv = direction_to_uv(d, environment.rotation_deg);
  const int x = std::clamp(int(uv.x * float(map.width())), 0, map.width() - 1);
  const int y = std::clamp(int(uv.y * float(map.height())), 0, map.height() - 1);
  return environment.scale * equirect_texel(map, x, y);
}

glm::vec3 radiance(const Environment& environment, glm::vec3 d) {
  if (environment.type == EnvironmentType::Equirect && environment.equirect) return equirect_nearest(environment, d);
  return environment_radiance(environment, d);
}

}  // namespace

glm::vec3 cube_direction(int face, float s, float t) {
  const float sc = 2.0f * s - 1.0f, tc = 2.0f * t - 1.0f;
  glm::vec3 d;
  switch (face) {  // inverse of table 8.19
    case 0: d = {1.0f, -tc, -sc}; break;
    case 1: d = {-1.0f, -tc, sc}; break;
    case 2: d = {sc, 1.0f, tc}; break;
    case 3: d = {sc, -1.0f, -tc}; break;
    case 4: d = {sc, -tc, 1.0f}; break;
    default: d = {-sc, -tc, -1.0f}; break;
  }
  return glm::normalize(d);
}

int cube_face(glm::vec3 d, float& s, float& t) {
  const glm::vec3 a = glm::abs(d);
  int face;
  float sc, tc, m;
  if (a.x >= a.y && a.x >= a.z) {
    face = d.x > 0.0f ? 0 : 1, m = a.x, sc = d.x > 0.0f ? -d.z : d.z, tc = -d.y;
  } else if (a.y >= a.z) {
    face = d.y > 0.0f ? 2 : 3, m = a.y, sc = d.x, tc = d.y > 0.0f ? d.z : -d.z;
  } else {
    face = d.z > 0.0f ? 4 : 5, m = a.z, sc = d.z > 0.0f ? d.x : -d.x, tc = -d.y;
  }
  s = 0.5f * (sc / m + 1.0f);
  t = 0.5f * (tc / m + 1.0f);
  return face;
}

double cube_texel_solid_angle(int size, int i, int j) {
  const double x0 = 2.0 * i / size - 1.0, x1 = 2.0 * (i + 1) / size - 1.0;
  const double y0 = 2.0 * j / size - 1.0, y1 = 2.0 * (j + 1) / size - 1.0;
  return corner_area(x1, y1) - corner_area(x0, y1) - corner_area(x1, y0) + corner_area(x0, y0);
}

double equirect_texel_solid_angle(int width, int height, int y) {
  return (2.0 * kPi / width) * (std::cos(kPi * y / height) - std::cos(kPi * (y + 1) / height));
}

CubeImage environment_to_cube(const Environment& environment, int size, int samples) {
  CubeImage cube;
  cube.size = size;
  const float step = 1.0f / float(size * samples);
  for (int face = 0; face < 6; ++face) {
    std::vector<glm::vec3>& texels = cube.faces[std::size_t(face)];
    texels.assign(std::size_t(size) * std::size_t(size), glm::vec3(0.0f));
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        glm::dvec3 sum(0.0);
        double weight = 0.0;
        for (int b = 0; b < samples; ++b)
          for (int a = 0; a < samples; ++a) {
            const float s = (float(i * samples + a) + 0.5f) * step, t = (float(j * samples + b) + 0.5f) * step;
            const double x = 2.0 * s - 1.0, y = 2.0 * t - 1.0;
            const double w = std::pow(1.0 + x * x + y * y, -1.5);  // dω/dA
            sum += w * glm::dvec3(radiance(environment, cube_direction(face, s, t)));
            weight += w;
          }
        texels[std::size_t(j) * std::size_t(size) + std::size_t(i)] = glm::vec3(sum / weight);
      }
  }
  return cube;
}

Image cube_to_equirect(const CubeImage& cube, int width, int height, int samples) {
  Image map(width, height, {"R", "G", "B"});
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      glm::dvec3 sum(0.0);
      double weight = 0.0;
      for (int b = 0; b < samples; ++b)
        for (int a = 0; a < samples; ++a) {
          const glm::vec2 uv((float(x) + (float(a) + 0.5f) / float(samples)) / float(width),
                             (float(y) + (float(b) + 0.5f) / float(samples)) / float(height));
          const double w = std::sin(kPi * uv.y);  // dω ∝ sin θ dθ dφ
          float s, t;
          const int face = cube_face(uv_to_direction(uv), s, t);
          const int i = std::clamp(int(s * float(cube.size)), 0, cube.size - 1);
          const int j = std::clamp(int(t * float(cube.size)), 0, cube.size - 1);
          sum += w * glm::dvec3(cube.texel(face, i, j));
          weight += w;
        }
      const glm::vec3 mean(sum / weight);
      for (int c = 0; c < 3; ++c) map.at(x, y, c) = mean[c];
    }
  return map;
}

glm::dvec3 cube_energy(const CubeImage& cube) {
  glm::dvec3 sum(0.0);
  for (int face = 0; face < 6; ++face)
    for (int j = 0; j < cube.size; ++j)
      for (int i = 0; i < cube.size; ++i)
        sum += cube_texel_solid_angle(cube.size, i, j) * glm::dvec3(cube.texel(face, i, j));
  return sum;
}

glm::dvec3 equirect_energy(const Image& map) {
  glm::dvec3 sum(0.0);
  for (int y = 0; y < map.height(); ++y) {
    const double omega = equirect_texel_solid_angle(map.width(), map.height(), y);
    for (int x = 0; x < map.width(); ++x)
      sum += omega * glm::dvec3(map.at(x, y, 0), map.at(x, y, 1), map.at(x, y, 2));
  }
  return sum;
}

}  // namespace duo::raster
