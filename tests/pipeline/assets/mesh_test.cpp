// Meshes: triangle and vertex counts of the generated shapes, outward CCW winding, and OBJ
// loading (polygons, missing normals/texcoords, shared vertices, errors naming file:line).
#include "pipeline/assets/mesh.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace pipette::pipeline {
namespace {

// Every triangle's geometric normal (from CCW winding) agrees with its vertices' normals.
void expectOutwardWinding(const Mesh& m) {
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const MeshVertex &a = m.vertices[m.indices[t]], &b = m.vertices[m.indices[t + 1]], &c = m.vertices[m.indices[t + 2]];
    glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
    ASSERT_GT(glm::length(n), 0.0f) << "degenerate triangle " << t / 3;
    ASSERT_GT(glm::dot(n, a.normal + b.normal + c.normal), 0.0f) << "triangle " << t / 3;
  }
}

TEST(Mesh, UvSphereCounts) {
  Mesh s = makeUvSphere(4, 8);
  EXPECT_EQ(s.triangleCount(), 2u * 8 * (4 - 1));  // 48: two pole fans of 8, two bands of 16
  EXPECT_EQ(s.vertices.size(), 5u * 9);
  expectOutwardWinding(s);
  for (const MeshVertex& v : s.vertices) EXPECT_NEAR(glm::length(v.position), 1.0f, 1e-5f);
  // Requested counts come out within 2%.
  for (uint32_t n : {2000u, 50000u, 500000u}) {
    size_t got = makeUvSphereWithTriangles(n).triangleCount();
    EXPECT_NEAR(double(got), double(n), 0.02 * n) << n;
  }
  EXPECT_EQ(makeUvSphereWithTriangles(2000).triangleCount(), 2024u);  // s = 23: 4*23*22
}

TEST(Mesh, CubeHasFlatFaces) {
  Mesh c = makeCube(0.5f);
  EXPECT_EQ(c.vertices.size(), 24u);
  EXPECT_EQ(c.triangleCount(), 12u);
  expectOutwardWinding(c);
  for (const MeshVertex& v : c.vertices) {
    EXPECT_FLOAT_EQ(glm::dot(v.position, v.normal), 0.5f);  // on the face plane
    EXPECT_FLOAT_EQ(std::max({std::fabs(v.position.x), std::fabs(v.position.y), std::fabs(v.position.z)}), 0.5f);
  }
}

TEST(Mesh, TorusAndPlane) {
  Mesh t = makeTorus(1.0f, 0.25f, 12, 6);
  EXPECT_EQ(t.triangleCount(), 2u * 12 * 6);
  expectOutwardWinding(t);
  Mesh p = makePlane(2.0f, 3);
  EXPECT_EQ(p.triangleCount(), 18u);
  EXPECT_EQ(p.vertices.size(), 16u);
  expectOutwardWinding(p);
}

std::string writeObj(const std::string& name, const std::string& text) {
  std::string path = (std::filesystem::temp_directory_path() / ("pipette_mesh_" + name)).string();
  std::ofstream(path) << text;
  return path;
}

TEST(Mesh, LoadsObjQuadWithoutNormalsOrTexcoords) {
  std::string path = writeObj("quad.obj",
                              "# a unit square in z = 0, as one quad\n"
                              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                              "f 1 2 3 4\n");
  Mesh m = loadObj(path);
  ASSERT_EQ(m.triangleCount(), 2u);  // fanned: (1 2 3), (1 3 4)
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  for (const MeshVertex& v : m.vertices) {
    EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));  // computed from the CCW winding
    EXPECT_EQ(v.texcoord, glm::vec2(0.0f));
    EXPECT_EQ(v.color, glm::vec4(1.0f));
  }
  EXPECT_EQ(m.vertices[2].position, glm::vec3(1, 1, 0));
  std::filesystem::remove(path);
}

TEST(Mesh, LoadsObjWithTexcoordsNormalsAndNegativeIndices) {
  std::string path = writeObj("tri.obj",
                              "v 0 0 0\nv 2 0 0\nv 0 2 0\n"
                              "vt 0 0\nvt 1 0\nvt 0 1\n"
                              "vn 0 0 -1\n"
                              "f 1/1/1 2/2/1 3/3/1\n"
                              "f -3/-3/-1 -1/-1/-1 -2/-2/-1\n");  // the same corners, reversed
  Mesh m = loadObj(path);
  ASSERT_EQ(m.triangleCount(), 2u);
  EXPECT_EQ(m.vertices.size(), 3u);  // identical index triples are shared
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 1}));
  EXPECT_EQ(m.vertices[1].texcoord, glm::vec2(1, 0));
  EXPECT_EQ(m.vertices[0].normal, glm::vec3(0, 0, -1));  // given normals are kept
  // Tangent follows +u = +x, projected against the normal.
  EXPECT_NEAR(m.vertices[0].tangent.x, 1.0f, 1e-6f);
  std::filesystem::remove(path);
}

TEST(Mesh, ObjErrorsNameFileAndLine) {
  std::string path = writeObj("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n\nf 1 2 7\n");
  try {
    loadObj(path);
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":6: vertex index 7 out of range (3 defined)");
  }
  try {
    loadObj("/nonexistent/model.obj");
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/model.obj: cannot open OBJ file");
  }
  std::string empty = writeObj("empty.obj", "v 0 0 0\n");
  EXPECT_THROW(loadObj(empty), MeshError);
  std::filesystem::remove(path);
  std::filesystem::remove(empty);
}

}  // namespace
}  // namespace pipette::pipeline
