#version 330
// The DAP test's shader: a fragment-only shader (drawn over the whole image) whose values the
// test computes on the host from the pixel it debugs. Line numbers are asserted by the test.
uniform vec3 uTint;
out vec4 fragColor;

float shade(float x) {
  float y = x * x;
  return y + 0.25;
}

void main() {
  vec2 uv = gl_FragCoord.xy / vec2(64.0, 32.0);
  float s = shade(uv.x);
  vec3 c = uTint * s;
  for (int i = 0; i < 3; i++) {
    c.y += 0.125;
  }
  fragColor = vec4(c, 1.0);
}
