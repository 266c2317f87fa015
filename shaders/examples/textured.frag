// Texture mapping, fragment stage: the surface colour comes from an image instead of a
// uniform. texture() looks the image up at the interpolated coordinate; with the default
// trilinear filter it blends the four nearest texels (bilinear) on the two mipmap levels
// closest to the pixel's footprint, so distant, shrunken bricks do not shimmer.
//
// From the repository's top folder (one command):
//   pipette render shaders/examples/textured.vert shaders/examples/textured.frag
//       shaders/examples/models/barrel.obj --texture uDiffuseMap=shaders/examples/textures/bricks.png,srgb
// `,srgb` says the image holds sRGB-encoded colours (as painted images do), so they are turned
// into linear light before the lighting maths. Add `,nearest` to see the texels as squares.
#version 330 core

in vec3 vNormal;
in vec2 vTexCoord;

uniform sampler2D uDiffuseMap;  // the image, bound by name with --texture
uniform vec3 uLightDir;         // direction TOWARD the light, view space
uniform vec3 uLightColor;
uniform vec3 uAmbient;

out vec4 fragColor;

void main() {
  // The texel colour is the material's diffuse colour ("albedo") at this point.
  vec3 albedo = texture(uDiffuseMap, vTexCoord).rgb;
  float diffuse = max(dot(normalize(vNormal), normalize(uLightDir)), 0.0);
  fragColor = vec4(albedo * (uAmbient + uLightColor * diffuse), 1.0);
}
