// Lambert (diffuse only), vertex stage: pass the view-space normal and the colour on.
#version 330 core

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vNormal;
out vec3 vColor;

void main() {
  vNormal = uNormalMatrix * aNormal;
  vColor = aColor;
  gl_Position = uProjection * uModelView * vec4(aPosition, 1.0);
}
