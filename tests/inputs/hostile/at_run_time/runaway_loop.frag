#version 330 core
out vec4 color;
uniform float uTime;
void main() {
  float x = 0.0;
  while (x >= 0.0) {
    x += 1.0;
  }
  color = vec4(x);
}
