// The fixed-function (compatibility profile) state a .shader_test drives: the projection
// and modelview matrices (`ortho`, `frustum`), the current colour (`color`), user clip planes
// (`clip plane`, `enable GL_CLIP_PLANEi`), two-sided colour and the shade model — and the
// legacy uniforms (gl_ModelViewProjectionMatrix, gl_NormalMatrix, gl_LightSource, ...) it feeds.
#pragma once
#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "frontend/uniform_data.hpp"

namespace pipette::shader_test {

struct LegacyUniformTarget;  // a uniform block and the legacy names it declares

class LegacyState {
 public:
  // glOrtho / glFrustum on the projection matrix after glLoadIdentity; modelview = identity.
  void ortho(double left, double right, double bottom, double top, double nearValue, double farValue);
  void frustum(double left, double right, double bottom, double top, double nearValue, double farValue);
  // glClipPlane: the plane is stored in eye coordinates, p * inverse(modelview).
  void setClipPlane(int index, const glm::dvec4& plane);
  void enableClipPlane(int index, bool on);

  glm::vec4 color{1.0f};                        // glColor: gl_Color with no colour array
  glm::vec4 secondaryColor{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  bool twoSidedColor = false;                   // GL_VERTEX_PROGRAM_TWO_SIDE
  bool flatShade = false;                       // glShadeModel(GL_FLAT)

  uint8_t clipPlanesEnabled() const { return clipEnabled_; }
  std::array<glm::vec4, 8> eyeClipPlanes() const;

  // Writes every legacy uniform `data` declares (lowered names, pipette_*).
  void writeUniforms(frontend::UniformData& data) const;

 private:
  void writeMatrices(LegacyUniformTarget& data) const;
  void writeLighting(LegacyUniformTarget& data) const;
  void writeMisc(LegacyUniformTarget& data) const;

  glm::dmat4 projection_{1.0};
  glm::dmat4 modelView_{1.0};
  std::array<glm::dvec4, 8> clipPlanes_{};
  uint8_t clipEnabled_ = 0;
};

}  // namespace pipette::shader_test
