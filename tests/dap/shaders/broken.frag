#version 330
out vec4 fragColor;

void main() {
  vec3 c = vec3(1.0, 0.5, 0.25);
  fragColor = vec4(c, 1.0) * undefinedName;
}
