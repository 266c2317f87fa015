#version 330 core
layout(location = 0) in vec3 aPosition;
void main() {
  float x = 0.0;
  while (x >= 0.0) {
    x += 1.0;
  }
  gl_Position = vec4(aPosition, x);
}
