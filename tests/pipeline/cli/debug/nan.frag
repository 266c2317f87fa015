// A NaN made on purpose (normalize of a zero vector) and a variable read before it is written,
// for the diagnoses of tests/pipeline/cli/debug_command_test.cpp.
#version 330 core
out vec4 fragColor;

void main() {
  vec3 zero = vec3(gl_FragCoord.x * 0.0);
  vec3 n = normalize(zero);
  float unset;
  float t = unset + 1.0;
  fragColor = vec4(n, t);
}
