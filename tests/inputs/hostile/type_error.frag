#version 330 core
out vec4 color;
void main() {
  color = vec3(1.0);
}
