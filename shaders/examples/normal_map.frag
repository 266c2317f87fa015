// Normal mapping, fragment stage: the geometry is a smooth cylinder, but the lighting uses a
// normal read from an image, so mortar lines and brick edges catch the light as if they were
// modelled. The normal map stores tangent-space unit vectors as colours, n * 0.5 + 0.5
// (flat = (0.5, 0.5, 1.0), the typical light blue); the TBN matrix turns one into view space.
//
// From the repository's top folder (one command):
//   pipette render shaders/examples/normal_map.vert shaders/examples/normal_map.frag
//       shaders/examples/models/barrel.obj --texture uDiffuseMap=shaders/examples/textures/bricks.png,srgb
//       --texture uNormalMap=shaders/examples/textures/bricks_normal.png
#version 330 core

in vec3 vViewPosition;
in vec2 vTexCoord;
in vec3 vTangent;
in vec3 vBitangent;
in vec3 vNormal;

uniform sampler2D uDiffuseMap;
uniform sampler2D uNormalMap;   // NOT sRGB: its numbers are directions, not colours
uniform vec3 uLightDir;            // direction TOWARD the light, view space
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform float uShininess;

out vec4 fragColor;

void main() {
  // Decode [0, 1] colours back to [-1, 1] components. (Scaling mapped.xy would exaggerate
  // or flatten the bumps; mapped = vec3(0, 0, 1) gives the plain geometric normal back.)
  vec3 mapped = texture(uNormalMap, vTexCoord).xyz * 2.0 - 1.0;
  // Columns T, B, N: tangent-space (x, y, z) -> view space. Interpolation shortens the
  // vectors, so normalize them again.
  mat3 tbn = mat3(normalize(vTangent), normalize(vBitangent), normalize(vNormal));
  vec3 n = normalize(tbn * mapped);

  vec3 albedo = texture(uDiffuseMap, vTexCoord).rgb;
  vec3 l = normalize(uLightDir);
  vec3 v = normalize(-vViewPosition);
  vec3 h = normalize(l + v);
  float diffuse = max(dot(n, l), 0.0);
  float specular = diffuse > 0.0 ? 0.3 * pow(max(dot(n, h), 0.0), uShininess) : 0.0;
  fragColor = vec4(albedo * (uAmbient + uLightColor * diffuse) + uLightColor * specular, 1.0);
}
