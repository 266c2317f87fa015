// Flat shading, fragment stage: the triangle's normal is the cross product of how the position
// changes across the screen (dFdx, dFdy); it is the same at every pixel of the triangle, so the
// Lambert term, and the colour, are constant per triangle.
#version 330 core

in vec3 vViewPosition;
flat in vec3 vColor;

uniform vec3 uLightDir;    // direction TOWARD the light, view space
uniform vec3 uLightColor;
uniform vec3 uAmbient;

out vec4 fragColor;

void main() {
  vec3 faceNormal = normalize(cross(dFdx(vViewPosition), dFdy(vViewPosition)));
  float diffuse = max(dot(faceNormal, normalize(uLightDir)), 0.0);
  fragColor = vec4(vColor * (uAmbient + uLightColor * diffuse), 1.0);
}
