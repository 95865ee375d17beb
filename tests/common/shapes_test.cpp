// Tessellation: closed, outward-facing, the sizes asked for.
#include <fstream>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "common/scene/shapes.h"
#include "common/util/error.h"
#include "tests/common/scoped_env.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

// Every triangle's winding agrees with its vertex normals (the shared convention).
void expect_winding_matches_normals(const TriangleMesh& m) {
  for (glm::uvec3 t : m.triangles) {
    glm::vec3 face = glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
    EXPECT_GT(glm::dot(face, m.normals[t.x]), 0.0f);
  }
}

TEST(Shapes, QuadUsesOneNormalAndTwoTriangles) {
  TriangleMesh q = make_quad({glm::vec3(0, 0, 0), glm::vec3(2, 0, 0), glm::vec3(2, 0, -3), glm::vec3(0, 0, -3)});
  ASSERT_EQ(q.triangles.size(), 2u);
  for (glm::vec3 n : q.normals) EXPECT_NEAR(glm::distance(n, glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
  expect_winding_matches_normals(q);
}

TEST(Shapes, BoxIsClosedAndOutward) {
  TriangleMesh b = make_box({2, 4, 6});
  ASSERT_EQ(b.triangles.size(), 12u);
  EXPECT_EQ(b.bounds().min, glm::vec3(-1, -2, -3));
  EXPECT_EQ(b.bounds().max, glm::vec3(1, 2, 3));
  for (std::size_t i = 0; i < b.positions.size(); ++i)
    EXPECT_GT(glm::dot(b.positions[i], b.normals[i]), 0.0f);  // normals point away from the centre
  expect_winding_matches_normals(b);
}

TEST(Shapes, SphereHasTheRadiusAndCountAsked) {
  for (int s : {0, 1, 3}) {
    TriangleMesh m = make_sphere(2.5f, s);
    EXPECT_EQ(m.triangles.size(), 20u << (2 * s));
    for (glm::vec3 p : m.positions) EXPECT_NEAR(glm::length(p), 2.5f, 1e-5f);
    expect_winding_matches_normals(m);
  }
  // Vertices are shared: a closed icosphere has V = T/2 + 2 (Euler).
  TriangleMesh m = make_sphere(1.0f, 2);
  EXPECT_EQ(m.positions.size(), m.triangles.size() / 2 + 2);
}

TEST(Shapes, TransformMovesPointsAndKeepsNormalsPerpendicular) {
  TriangleMesh q = make_quad({glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 1, 0), glm::vec3(0, 1, 0)});
  // Non-uniform scale then a shear-free rotation: normals need the inverse transpose.
  glm::mat4 m = glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), glm::vec3(1, 0, 0));
  m = glm::scale(m, glm::vec3(3, 1, 0.5f));
  TriangleMesh t = q;
  transform_mesh(t, m);
  glm::vec3 e1 = t.positions[1] - t.positions[0], e2 = t.positions[3] - t.positions[0];
  EXPECT_NEAR(glm::dot(t.normals[0], e1), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(t.normals[0], e2), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(t.normals[0]), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::length(e1), 3.0f, 1e-5f);
}

class ObjLimits : public test::TempDirTest {};

// DUO_MAX_TRIANGLES was checked only once the whole OBJ was parsed (55 s and
// 3.4 GB for 20 M faces under a cap of 1000): the refusal now comes at the
// face that passes the cap, before tinyobjloader parses anything.
TEST_F(ObjLimits, TriangleCapRefusesAtTheFaceThatPassesIt) {
  const std::filesystem::path obj = dir / "many.obj";
  {
    std::ofstream out(obj);
    out << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
    for (int i = 0; i < 100'000; ++i) out << "f 1 2 3\nf 2 4 3\n";  // 200k faces
  }
  const test::ScopedEnv cap("DUO_MAX_TRIANGLES", "1000");
  try {
    load_obj(obj);
    FAIL() << "200k triangles loaded under a cap of 1000";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(obj.string() + ":1005:"), std::string::npos) << "names the line of face 1001: " << what;
    EXPECT_NE(what.find("1001 triangles, above the limit of 1000"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace duo
