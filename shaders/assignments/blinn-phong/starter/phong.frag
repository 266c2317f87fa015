// Blinn-Phong assignment: write the fragment stage.
//
// Light a surface point with the Blinn-Phong model:
//   colour = albedo * (ambient + lightColor * diffuse) + lightColor * specular
//   diffuse  = max(N . L, 0)
//   specular = max(N . H, 0) ^ shininess, with H = normalize(L + V), and 0 where diffuse is 0
// N is the surface normal, L the direction toward the light, V the direction toward the
// camera (which sits at the view-space origin). All three must be unit length.
#version 330 core

in vec3 vViewPosition;   // this point, view space
in vec3 vNormal;         // the interpolated normal, view space
in vec3 vColor;          // the surface's albedo

uniform vec3 uLightDir;    // direction TOWARD the light, view space
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform float uShininess;

out vec4 fragColor;

void main() {
  // TODO: compute normal, light, view and halfway, then diffuse and specular.
  fragColor = vec4(vColor * uAmbient, 1.0);
}
