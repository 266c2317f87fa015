// OBJ loading (tinyobjloader parses; this file fans polygons, shares vertices, checks indices
// and names the offending line) and the normal and tangent computations.
#include "pipeline/assets/mesh.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <tiny_obj_loader.h>

#include "pipeline/assets/obj_check.hpp"

namespace pipette::pipeline {
namespace {

// 1-based line numbers of the `f` lines, in file order (tinyobjloader keeps faces in order).
std::vector<uint32_t> faceLines(const std::string& text) {
  std::vector<uint32_t> lines;
  std::istringstream in(text);
  std::string line;
  for (uint32_t n = 1; std::getline(in, line); ++n) {
    size_t p = line.find_first_not_of(" \t");
    if (p != std::string::npos && line[p] == 'f' && p + 1 < line.size() && (line[p + 1] == ' ' || line[p + 1] == '\t'))
      lines.push_back(n);
  }
  return lines;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshError(path + ": cannot open OBJ file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Builds the mesh from tinyobjloader's output; `where(face)` gives "file:line" for messages.
class ObjAssembler {
 public:
  ObjAssembler(const tinyobj::attrib_t& attrib, std::string path, std::vector<uint32_t> lines)
      : attrib_(attrib), path_(std::move(path)), lines_(std::move(lines)) {}

  void addShape(const tinyobj::shape_t& shape) {
    size_t offset = 0;
    for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f, ++face_) {
      uint32_t n = shape.mesh.num_face_vertices[f];
      std::vector<uint32_t> corners;
      for (uint32_t k = 0; k < n; ++k) corners.push_back(vertexFor(shape.mesh.indices[offset + k]));
      offset += n;
      // A convex polygon v0 v1 ... vn-1 fans into (v0, vk, vk+1).
      for (uint32_t k = 1; k + 1 < n; ++k)
        mesh_.indices.insert(mesh_.indices.end(), {corners[0], corners[k], corners[k + 1]});
    }
  }

  Mesh finish() {
    if (mesh_.indices.empty()) throw MeshError(path_ + ": no faces in OBJ file");
    if (missingNormals_) computeNormals(mesh_);
    computeTangents(mesh_);
    return std::move(mesh_);
  }

 private:
  std::string where() const {
    if (face_ < lines_.size()) return path_ + ":" + std::to_string(lines_[face_]);
    return path_;
  }

  void check(int index, size_t count, const char* what) const {
    if (index < 0 || size_t(index) >= count)
      throw MeshError(where() + ": " + what + " index " + std::to_string(index + 1) + " out of range (" +
                      std::to_string(count) + " defined)");
  }

  uint32_t vertexFor(const tinyobj::index_t& idx) {
    auto key = std::make_tuple(idx.vertex_index, idx.texcoord_index, idx.normal_index);
    auto [it, inserted] = shared_.try_emplace(key, uint32_t(mesh_.vertices.size()));
    if (!inserted) return it->second;
    check(idx.vertex_index, attrib_.vertices.size() / 3, "vertex");
    MeshVertex v;
    const float* p = &attrib_.vertices[3 * size_t(idx.vertex_index)];
    v.position = {p[0], p[1], p[2]};
    if (attrib_.colors.size() >= attrib_.vertices.size()) {
      const float* c = &attrib_.colors[3 * size_t(idx.vertex_index)];
      v.color = {c[0], c[1], c[2], 1.0f};
    }
    if (idx.texcoord_index >= 0) {
      check(idx.texcoord_index, attrib_.texcoords.size() / 2, "texcoord");
      v.texcoord = {attrib_.texcoords[2 * size_t(idx.texcoord_index)], attrib_.texcoords[2 * size_t(idx.texcoord_index) + 1]};
    }
    if (idx.normal_index >= 0) {
      check(idx.normal_index, attrib_.normals.size() / 3, "normal");
      const float* q = &attrib_.normals[3 * size_t(idx.normal_index)];
      v.normal = {q[0], q[1], q[2]};
    } else {
      missingNormals_ = true;
    }
    mesh_.vertices.push_back(v);
    return it->second;
  }

  const tinyobj::attrib_t& attrib_;
  std::string path_;
  std::vector<uint32_t> lines_;
  size_t face_ = 0;
  bool missingNormals_ = false;
  std::map<std::tuple<int, int, int>, uint32_t> shared_;
  Mesh mesh_;
};

// tinyobjloader's messages end in newlines and sometimes carry "line N"; prefix the file.
std::string prefixed(const std::string& path, std::string message) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  return path + ": " + message;
}

}  // namespace

Mesh loadObj(const std::string& path) {
  std::string text = readText(path);
  checkObjText(path, text);
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  std::istringstream in(text);
  // No material reader: Pipette takes colours from shaders, not .mtl files.
  bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, nullptr,
                             /*triangulate=*/false, /*default_vcols_fallback=*/false);
  if (!ok || !err.empty()) throw MeshError(prefixed(path, err.empty() ? "cannot parse OBJ file" : err));
  ObjAssembler assembler(attrib, path, faceLines(text));
  for (const tinyobj::shape_t& shape : shapes) assembler.addShape(shape);
  return assembler.finish();
}

void computeNormals(Mesh& mesh) {
  // Sum the unnormalised face normal cross(b - a, c - a), whose length is twice the area, into
  // every vertex sharing the corner's position, so big faces weigh more and seams stay smooth.
  auto hash = [](const glm::vec3& p) {
    std::hash<float> h;
    return h(p.x) ^ (h(p.y) * 31) ^ (h(p.z) * 977);
  };
  std::unordered_map<glm::vec3, glm::vec3, decltype(hash)> sum(mesh.vertices.size(), hash);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::vec3& a = mesh.vertices[mesh.indices[t]].position;
    const glm::vec3& b = mesh.vertices[mesh.indices[t + 1]].position;
    const glm::vec3& c = mesh.vertices[mesh.indices[t + 2]].position;
    glm::vec3 n = glm::cross(b - a, c - a);
    for (int k = 0; k < 3; ++k) sum[mesh.vertices[mesh.indices[t + k]].position] += n;
  }
  for (MeshVertex& v : mesh.vertices) {
    glm::vec3 n = sum[v.position];
    float len = glm::length(n);
    v.normal = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

void computeTangents(Mesh& mesh) {
  // For a triangle with edges e1, e2 and texcoord deltas (du1, dv1), (du2, dv2), the tangent
  // T (direction of increasing u) and bitangent B solve e1 = du1 T + dv1 B, e2 = du2 T + dv2 B.
  std::vector<glm::vec3> tan(mesh.vertices.size(), glm::vec3(0.0f)), bit(mesh.vertices.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    const MeshVertex &a = mesh.vertices[i0], &b = mesh.vertices[i1], &c = mesh.vertices[i2];
    glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
    glm::vec2 d1 = b.texcoord - a.texcoord, d2 = c.texcoord - a.texcoord;
    float det = d1.x * d2.y - d2.x * d1.y;
    if (std::fabs(det) < 1e-20f) continue;
    glm::vec3 T = (e1 * d2.y - e2 * d1.y) / det, B = (e2 * d1.x - e1 * d2.x) / det;
    for (uint32_t i : {i0, i1, i2}) tan[i] += T, bit[i] += B;
  }
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    MeshVertex& v = mesh.vertices[i];
    glm::vec3 t = tan[i] - v.normal * glm::dot(v.normal, tan[i]);  // Gram-Schmidt
    float len = glm::length(t);
    if (len < 1e-20f) continue;  // no usable texcoords: leave the slot as it was
    t /= len;
    float w = glm::dot(glm::cross(v.normal, t), bit[i]) < 0.0f ? -1.0f : 1.0f;
    v.tangent = glm::vec4(t, w);
  }
}

}  // namespace pipette::pipeline
