// Benchmark: fractal value noise with domain warping, as in the Book of Shaders' "fbm"
// chapter. noise() blends pseudo-random values at the four corners of a lattice cell with a
// smooth (Hermite) curve; fbm() adds octaves of it, each at twice the frequency and half the
// amplitude (rotated, so the lattice does not show); domain warping feeds fbm's own output
// back in as an offset of where it is looked up, which makes the marbled swirls.
// Used by pipette-bench (bench/pipette_bench.cpp) on a full-screen 800x600 quad.
#version 330 core

uniform vec2 uResolution;
uniform float uTime;

out vec4 fragColor;

// A pseudo-random number in [0, 1) for each lattice point.
float hash(vec2 p) {
  p = fract(p * vec2(123.34, 456.21));
  p += dot(p, p + 45.32);
  return fract(p.x * p.y);
}

float noise(vec2 p) {
  vec2 cell = floor(p);
  vec2 f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  float a = hash(cell);
  float b = hash(cell + vec2(1.0, 0.0));
  float c = hash(cell + vec2(0.0, 1.0));
  float d = hash(cell + vec2(1.0, 1.0));
  return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}

const int kOctaves = 8;

float fbm(vec2 p) {
  float value = 0.0;
  float amplitude = 0.5;
  mat2 rotation = mat2(0.8, 0.6, -0.6, 0.8);
  for (int i = 0; i < kOctaves; i++) {
    value += amplitude * noise(p);
    p = rotation * p * 2.0 + vec2(17.0, 9.0);
    amplitude *= 0.5;
  }
  return value;
}

void main() {
  vec2 p = gl_FragCoord.xy / uResolution.y * 3.0;
  vec2 q = vec2(fbm(p), fbm(p + vec2(5.2, 1.3)));
  vec2 r = vec2(fbm(p + 4.0 * q + vec2(1.7, 9.2) + 0.15 * uTime),
                fbm(p + 4.0 * q + vec2(8.3, 2.8) + 0.126 * uTime));
  float f = fbm(p + 4.0 * r);
  vec3 color = mix(vec3(0.1, 0.3, 0.4), vec3(0.7, 0.65, 0.5), clamp(f * f * 4.0, 0.0, 1.0));
  color = mix(color, vec3(0.0, 0.1, 0.2), clamp(length(q), 0.0, 1.0));
  color = mix(color, vec3(0.8, 0.9, 1.0), clamp(r.x, 0.0, 1.0));
  fragColor = vec4((f * f * f + 0.6 * f * f + 0.5 * f) * color, 1.0);
}
