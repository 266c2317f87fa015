// Benchmark: many point lights, as lighting tutorials build them. The lights are a local
// array of structs filled in one loop, then a second loop adds each light's Blinn-Phong
// contribution with a smooth distance falloff, through a helper that takes the light struct.
// The surface is a gently bumped floor seen from above.
// Used by pipette-bench (bench/pipette_bench.cpp) on a full-screen 800x600 quad.
#version 330 core

uniform vec2 uResolution;
uniform float uTime;

out vec4 fragColor;

struct PointLight {
  vec3 position;
  vec3 color;
  float radius;  // no light beyond this distance
};

const int kLights = 16;

// The light reaching `position` from `light`: inverse-square, faded to zero at the radius.
vec3 shade(PointLight light, vec3 position, vec3 normal, vec3 toEye, float shininess) {
  vec3 toLight = light.position - position;
  float distance = length(toLight);
  toLight /= distance;
  float fade = clamp(1.0 - pow(distance / light.radius, 4.0), 0.0, 1.0);
  float attenuation = fade * fade / (1.0 + distance * distance);
  float diffuse = max(dot(normal, toLight), 0.0);
  vec3 halfway = normalize(toLight + toEye);
  float specular = diffuse > 0.0 ? pow(max(dot(normal, halfway), 0.0), shininess) : 0.0;
  return light.color * attenuation * (diffuse + 0.5 * specular);
}

void main() {
  vec2 uv = gl_FragCoord.xy / uResolution;
  vec3 position = vec3((uv.x - 0.5) * 8.0 * uResolution.x / uResolution.y, 0.0, (uv.y - 0.5) * 8.0);
  vec3 normal = normalize(vec3(0.15 * sin(position.x * 3.0), 1.0, 0.15 * cos(position.z * 3.0)));
  vec3 toEye = normalize(vec3(0.0, 6.0, 2.0) - position);

  PointLight lights[kLights];
  for (int i = 0; i < kLights; i++) {
    float angle = 6.2831853 * float(i) / float(kLights) + 0.3 * uTime;
    float ring = 1.5 + 1.5 * float(i % 3);
    lights[i].position = vec3(ring * cos(angle), 0.6 + 0.2 * float(i % 4), ring * sin(angle));
    lights[i].color = 0.6 + 0.4 * cos(vec3(0.0, 2.1, 4.2) + float(i));
    lights[i].radius = 2.5 + 0.5 * float(i % 2);
  }

  vec3 color = vec3(0.02);
  for (int i = 0; i < kLights; i++) color += shade(lights[i], position, normal, toEye, 32.0);
  fragColor = vec4(pow(color / (1.0 + color), vec3(1.0 / 2.2)), 1.0);
}
