// Benchmark: the textured scene's fragment stage: a diffuse texture and a tangent-space normal
// map, both mipmapped and sampled trilinearly, lit by one directional light (Blinn-Phong).
// The normal map stores unit vectors as colours, n * 0.5 + 0.5; the TBN matrix (columns T, B,
// N) turns one from tangent space into view space.
// Used by pipette-bench (bench/pipette_bench.cpp).
#version 330 core

in vec3 vViewPosition;
in vec2 vTexCoord;
in vec3 vTangent;
in vec3 vBitangent;
in vec3 vNormal;

uniform sampler2D uDiffuseMap;
uniform sampler2D uNormalMap;
uniform vec3 uLightDir;  // toward the light, view space

out vec4 fragColor;

void main() {
  vec3 mapped = texture(uNormalMap, vTexCoord).xyz * 2.0 - 1.0;
  mat3 tbn = mat3(normalize(vTangent), normalize(vBitangent), normalize(vNormal));
  vec3 n = normalize(tbn * mapped);
  vec3 albedo = texture(uDiffuseMap, vTexCoord).rgb;
  vec3 l = normalize(uLightDir);
  vec3 v = normalize(-vViewPosition);
  vec3 h = normalize(l + v);
  float diffuse = max(dot(n, l), 0.0);
  float specular = diffuse > 0.0 ? 0.4 * pow(max(dot(n, h), 0.0), 48.0) : 0.0;
  vec3 color = albedo * (0.12 + diffuse) + vec3(specular);
  float fog = exp(-0.02 * length(vViewPosition));
  fragColor = vec4(mix(vec3(0.6, 0.65, 0.7), color, fog), 1.0);
}
