// Gouraud shading, fragment stage: nothing left to compute; the colour arrives interpolated.
#version 330 core

in vec3 vColor;
out vec4 fragColor;

void main() {
  fragColor = vec4(vColor, 1.0);
}
