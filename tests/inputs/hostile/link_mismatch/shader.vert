#version 330 core
layout(location = 0) in vec3 aPosition;
out vec3 vNormal;
void main() {
  vNormal = aPosition;
  gl_Position = vec4(aPosition, 1.0);
}
