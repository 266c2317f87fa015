// Phong shading, fragment stage: Blinn-Phong lighting at every pixel with the interpolated
// normal, which gives a sharp, round highlight even on a coarse mesh.
#version 330 core

in vec3 vViewPosition;
in vec3 vNormal;
in vec3 vColor;

uniform vec3 uLightDir;    // direction TOWARD the light, view space
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform float uShininess;

out vec4 fragColor;

void main() {
  vec3 n = normalize(vNormal);
  vec3 l = normalize(uLightDir);
  vec3 v = normalize(-vViewPosition);  // toward the camera at the view-space origin
  vec3 h = normalize(l + v);
  float diffuse = max(dot(n, l), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), uShininess) : 0.0;
  fragColor = vec4(vColor * (uAmbient + uLightColor * diffuse) + uLightColor * specular, 1.0);
}
