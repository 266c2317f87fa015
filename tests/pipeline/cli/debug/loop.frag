// The scripted debug sessions' shader (tests/pipeline/cli/debug_command_test.cpp): a loop, a
// call and values made from gl_FragCoord, all of which the test computes on the host.
#version 330 core
out vec4 fragColor;

float weight(float k) {
  float w = k * 0.5;
  return w;
}

void main() {
  float sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    sum += weight(float(i));
  }
  vec2 p = gl_FragCoord.xy;
  float shade = sum / 3.0 * (p.x / 16.0);
  fragColor = vec4(shade, 0.25, p.y / 16.0, 1.0);
}
