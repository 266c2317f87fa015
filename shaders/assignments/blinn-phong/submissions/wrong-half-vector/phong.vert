// Blinn-Phong assignment, the instructor's solution: vertex stage. Moves the position and the
// normal into view space; both are interpolated across the triangle.
#version 330 core

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;  // inverse transpose of uModelView's upper 3x3

out vec3 vViewPosition;
out vec3 vNormal;
out vec3 vColor;

void main() {
  vec4 viewPosition = uModelView * vec4(aPosition, 1.0);
  vViewPosition = viewPosition.xyz;
  vNormal = uNormalMatrix * aNormal;
  vColor = aColor;
  gl_Position = uProjection * viewPosition;
}
