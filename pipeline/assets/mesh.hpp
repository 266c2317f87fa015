// Indexed triangle meshes the renderer draws: generated shapes (UV sphere, cube, torus,
// plane) and Wavefront OBJ files (through tinyobjloader), with position, normal, colour,
// texcoord and a tangent slot per vertex. Triangles wind counter-clockwise seen from outside.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace pipette::pipeline {

struct MeshVertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::vec4 color{1.0f};
  glm::vec2 texcoord{0.0f};
  glm::vec4 tangent{0.0f};  // xyz tangent along +u, w = handedness (bitangent = w * cross(n, t))
};

struct Mesh {
  std::vector<MeshVertex> vertices;
  std::vector<uint32_t> indices;  // three per triangle
  size_t triangleCount() const { return indices.size() / 3; }
};

// An OBJ that cannot be used; what() starts with "file:line: " when the line is known.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Unit-radius-scaled UV sphere centred at the origin: `stacks` bands from pole to pole,
// `slices` around. The pole bands are fans, so it has exactly 2 * slices * (stacks - 1)
// triangles and (stacks + 1) * (slices + 1) vertices (the u = 1 seam is duplicated).
// Colour is normal * 0.5 + 0.5.
Mesh makeUvSphere(uint32_t stacks, uint32_t slices, float radius = 1.0f);
// A UV sphere with slices = 2 * stacks and close to `triangles` triangles (4 s (s - 1)).
Mesh makeUvSphereWithTriangles(uint32_t triangles, float radius = 1.0f);
// Cube [-halfExtent, halfExtent]^3: 24 vertices (4 per face, flat normals), 12 triangles,
// each face's texcoords spanning [0,1]^2.
Mesh makeCube(float halfExtent = 1.0f);
// Torus around +y: `rings` segments around the main circle, `sides` around the tube.
// 2 * rings * sides triangles.
Mesh makeTorus(float majorRadius, float minorRadius, uint32_t rings, uint32_t sides);
// Square in the xz plane at y = 0, side `size`, facing +y, `divisions` cells along each side.
Mesh makePlane(float size, uint32_t divisions);

// Loads an OBJ: polygons are fanned into triangles; vertices are shared where position,
// texcoord and normal indices agree. Missing normals are computed (area-weighted, smooth
// per position); missing texcoords are 0; missing colours are white.
Mesh loadObj(const std::string& path);

// Area-weighted smooth normals, shared between vertices with bit-identical positions.
void computeNormals(Mesh& mesh);
// Per-vertex tangents from texcoord gradients (Lengyel's method), orthogonalised to normals.
void computeTangents(Mesh& mesh);

}  // namespace pipette::pipeline
