// Lambert (diffuse only), fragment stage: brightness is the cosine of the angle between the
// surface normal and the direction to the light, clamped at zero for surfaces facing away.
#version 330 core

in vec3 vNormal;
in vec3 vColor;

uniform vec3 uLightDir;    // direction TOWARD the light, view space
uniform vec3 uLightColor;
uniform vec3 uAmbient;

out vec4 fragColor;

void main() {
  float diffuse = max(dot(normalize(vNormal), normalize(uLightDir)), 0.0);
  fragColor = vec4(vColor * (uAmbient + uLightColor * diffuse), 1.0);
}
