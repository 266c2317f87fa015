// Environment mapping, fragment stage: a mirror. The ray from the eye bounces off the surface
// (reflect(I, N) = I - 2 dot(N, I) N) and the cube map says what the world looks like in that
// direction: the direction's largest component picks one of the six faces, the other two
// where on it.
//
// From the repository's top folder (one command; `checkerboard` on a samplerCube makes six
// tinted faces: +X red, -X cyan, +Y green, -Y magenta, +Z blue, -Z yellow):
//   pipette render shaders/examples/environment_map.vert shaders/examples/environment_map.frag
//       --texture uEnvironment=checkerboard
// A real sky is a PNG strip of six square faces, left to right +X -X +Y -Y +Z -Z.
#version 330 core

in vec3 vWorldPosition;
in vec3 vWorldNormal;

uniform samplerCube uEnvironment;
uniform vec3 uCameraPos;   // world space

out vec4 fragColor;

void main() {
  vec3 n = normalize(vWorldNormal);
  vec3 incident = normalize(vWorldPosition - uCameraPos);  // from the eye to the surface
  vec3 r = reflect(incident, n);
  fragColor = vec4(texture(uEnvironment, r).rgb, 1.0);
}
