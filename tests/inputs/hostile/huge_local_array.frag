#version 330 core
out vec4 color;
void main() {
  float values[100000000];
  values[int(gl_FragCoord.x)] = 1.0;
  color = vec4(values[0]);
}
