// A submission that forgets to renormalize the interpolated normal.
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
  vec3 normal = vNormal;                    // the interpolated normal, as it arrives
  vec3 light = normalize(uLightDir);
  vec3 view = normalize(-vViewPosition);    // toward the camera, which sits at the origin
  vec3 halfway = normalize(light + view);   // Blinn's half vector
  float diffuse = max(dot(normal, light), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(normal, halfway), 0.0), uShininess) : 0.0;
  fragColor = vec4(vColor * (uAmbient + uLightColor * diffuse) + uLightColor * specular, 1.0);
}
