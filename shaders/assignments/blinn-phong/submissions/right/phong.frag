#version 330 core
// A correct submission, written differently from the reference (same mathematics).
in vec3 vViewPosition;
in vec3 vNormal;
in vec3 vColor;
uniform vec3 uLightDir;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform float uShininess;
out vec4 fragColor;

void main() {
  vec3 N = normalize(vNormal);
  vec3 L = normalize(uLightDir);
  vec3 V = normalize(-vViewPosition);
  vec3 H = normalize(L + V);
  float nl = max(dot(N, L), 0.0);
  float spec = 0.0;
  if (nl > 0.0) spec = pow(max(dot(N, H), 0.0), uShininess);
  fragColor = vec4(vColor * (uAmbient + uLightColor * nl) + uLightColor * spec, 1.0);
}
