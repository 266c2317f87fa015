#version 330 core
out vec4 color;
void main() {
  float x = 0.0;
  // Only the fragment at the left edge loops for ever; its neighbours finish at once.
  while (gl_FragCoord.x < 1.0 && x >= 0.0) {
    x += 1.0;
  }
  color = vec4(x);
}
