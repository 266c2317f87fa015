// The camera and transform maths of a Scene: look-at view matrices, OpenGL perspective
// projections and model matrices, all through GLM with GL's conventions (right-handed,
// clip-space z in [-w, w]).
#include "pipeline/scene/scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace pipette::pipeline {

glm::mat4 Camera::viewMatrix() const {
  // lookAt builds the rotation whose rows are the camera's right, up and backward axes
  // (backward = position - target, so the camera looks down its -z) and moves the camera to
  // the origin: view = R * translate(-position).
  return glm::lookAt(position, target, up);
}

glm::mat4 Camera::projectionMatrix(float aspect) const {
  // gluPerspective: x and y are scaled by cot(fov/2) (x also by 1/aspect) so the frustum's
  // sides land on ndc +-1; z is mapped so that -near -> -1 and -far -> +1 after the divide
  // by w = -z_view, which keeps depth precision highest near the camera.
  return glm::perspective(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
}

glm::mat4 Transform::matrix() const {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
  m = glm::rotate(m, glm::radians(rotateDegrees.z), glm::vec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(rotateDegrees.y), glm::vec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(rotateDegrees.x), glm::vec3(1, 0, 0));
  return glm::scale(m, scale);
}

}  // namespace pipette::pipeline
