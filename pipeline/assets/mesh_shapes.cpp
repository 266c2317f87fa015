// Generated meshes: UV sphere, cube, torus, plane. Each is a grid of vertices in (u, v)
// joined by two triangles a cell, wound counter-clockwise seen from outside.
#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "pipeline/assets/mesh.hpp"

namespace pipette::pipeline {
namespace {

constexpr float kPi = 3.14159265358979323846f;

// The triangles of a grid of `rows` x `columns` cells whose vertices are stored row by row,
// `columns` + 1 a row. Cell (i, j) has the corners a = (i, j), b = (i, j + 1), c = (i + 1, j),
// d = (i + 1, j + 1) and becomes the triangles a b c and b d c, which are counter-clockwise
// seen from outside when rows climb and columns run to the right; when rows run down instead
// (`rowsRunDown`) they are a c b and b c d. With `poles`, the first and last rows meet at a
// point, and the triangle of each of their cells that would be degenerate there is left out.
void addGridTriangles(Mesh& m, uint32_t rows, uint32_t columns, bool rowsRunDown, bool poles) {
  for (uint32_t i = 0; i < rows; ++i)
    for (uint32_t j = 0; j < columns; ++j) {
      const uint32_t a = i * (columns + 1) + j, b = a + 1, c = a + columns + 1, d = c + 1;
      const std::array<uint32_t, 3> first = rowsRunDown ? std::array{a, c, b} : std::array{a, b, c};
      const std::array<uint32_t, 3> second = rowsRunDown ? std::array{b, c, d} : std::array{b, d, c};
      if (!(poles && i == 0)) m.indices.insert(m.indices.end(), first.begin(), first.end());
      if (!(poles && i == rows - 1)) m.indices.insert(m.indices.end(), second.begin(), second.end());
    }
}

}  // namespace

Mesh makeUvSphere(uint32_t stacks, uint32_t slices, float radius) {
  stacks = std::max(stacks, 2u);
  slices = std::max(slices, 3u);
  Mesh m;
  for (uint32_t i = 0; i <= stacks; ++i) {
    float theta = kPi * float(i) / float(stacks);  // 0 at the north pole (+y)
    for (uint32_t j = 0; j <= slices; ++j) {
      float phi = 2.0f * kPi * float(j) / float(slices);
      MeshVertex v;
      v.normal = {std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
      v.position = v.normal * radius;
      v.color = glm::vec4(v.normal * 0.5f + 0.5f, 1.0f);
      v.texcoord = {float(j) / float(slices), 1.0f - float(i) / float(stacks)};
      // d(position)/d(phi) points along +u: (cos phi, 0, -sin phi).
      v.tangent = {std::cos(phi), 0.0f, -std::sin(phi), 1.0f};
      m.vertices.push_back(v);
    }
  }
  addGridTriangles(m, stacks, slices, /*rowsRunDown=*/true, /*poles=*/true);  // row 0 is the north pole
  return m;
}

Mesh makeUvSphereWithTriangles(uint32_t triangles, float radius) {
  // 4 s (s - 1) = n  =>  s = (1 + sqrt(1 + n)) / 2.
  auto stacks = uint32_t(std::lround((1.0 + std::sqrt(1.0 + double(triangles))) / 2.0));
  stacks = std::max(stacks, 2u);
  return makeUvSphere(stacks, 2 * stacks, radius);
}

Mesh makeCube(float h) {
  // Per face: normal, and the u and v directions (u x v = normal, so the face is CCW).
  const glm::vec3 faces[6][3] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  Mesh m;
  for (const auto& f : faces) {
    auto base = uint32_t(m.vertices.size());
    for (int k = 0; k < 4; ++k) {
      float su = (k & 1) ? 1.0f : -1.0f, sv = (k & 2) ? 1.0f : -1.0f;
      MeshVertex v;
      v.normal = f[0];
      v.position = (f[0] + su * f[1] + sv * f[2]) * h;
      v.color = glm::vec4(f[0] * 0.5f + 0.5f, 1.0f);
      v.texcoord = {su * 0.5f + 0.5f, sv * 0.5f + 0.5f};
      v.tangent = glm::vec4(f[1], 1.0f);
      m.vertices.push_back(v);
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 3, base, base + 3, base + 2});
  }
  return m;
}

Mesh makeTorus(float majorRadius, float minorRadius, uint32_t rings, uint32_t sides) {
  rings = std::max(rings, 3u);
  sides = std::max(sides, 3u);
  Mesh m;
  for (uint32_t i = 0; i <= sides; ++i) {  // rows: around the tube
    float psi = 2.0f * kPi * float(i) / float(sides);
    for (uint32_t j = 0; j <= rings; ++j) {  // columns: around the main circle
      float phi = 2.0f * kPi * float(j) / float(rings);
      glm::vec3 out{std::sin(phi), 0.0f, std::cos(phi)};  // from the axis towards the tube centre
      MeshVertex v;
      v.normal = out * std::cos(psi) + glm::vec3(0, std::sin(psi), 0);
      v.position = out * majorRadius + v.normal * minorRadius;
      v.color = glm::vec4(v.normal * 0.5f + 0.5f, 1.0f);
      v.texcoord = {float(j) / float(rings), float(i) / float(sides)};
      v.tangent = {std::cos(phi), 0.0f, -std::sin(phi), 1.0f};
      m.vertices.push_back(v);
    }
  }
  // Seen from outside, rows climb the tube (psi) and columns run right (phi).
  addGridTriangles(m, sides, rings, /*rowsRunDown=*/false, /*poles=*/false);
  return m;
}

Mesh makePlane(float size, uint32_t divisions) {
  divisions = std::max(divisions, 1u);
  Mesh m;
  for (uint32_t i = 0; i <= divisions; ++i)
    for (uint32_t j = 0; j <= divisions; ++j) {
      MeshVertex v;
      float u = float(j) / float(divisions), t = float(i) / float(divisions);
      // Row i runs towards -z (away from a viewer on +z), so (u, t) is CCW seen from +y.
      v.position = {(u - 0.5f) * size, 0.0f, (0.5f - t) * size};
      v.normal = {0.0f, 1.0f, 0.0f};
      v.texcoord = {u, t};
      v.tangent = {1.0f, 0.0f, 0.0f, 1.0f};
      m.vertices.push_back(v);
    }
  addGridTriangles(m, divisions, divisions, /*rowsRunDown=*/false, /*poles=*/false);
  return m;
}

}  // namespace pipette::pipeline
