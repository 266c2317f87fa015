// Benchmark: a signed-distance-field raymarcher, the kind Shadertoy is full of. The scene is
// a function map(p) giving the distance from p to the nearest surface; a ray steps forward by
// that distance until it is close enough to a surface (sphere tracing), the normal is the
// gradient of map() by central differences, and a second march towards the light gives a
// soft shadow (the closest miss, relative to the distance travelled, darkens the point).
// Used by pipette-bench (bench/pipette_bench.cpp) on a full-screen 800x600 quad.
#version 330 core

uniform vec2 uResolution;
uniform float uTime;

out vec4 fragColor;

float sdSphere(vec3 p, float radius) { return length(p) - radius; }

float sdBox(vec3 p, vec3 halfSize) {
  vec3 q = abs(p) - halfSize;
  return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
}

float sdTorus(vec3 p, vec2 radii) {
  vec2 q = vec2(length(p.xz) - radii.x, p.y);
  return length(q) - radii.y;
}

// The union of two shapes with a rounded seam of width k (polynomial smooth minimum).
float smoothUnion(float a, float b, float k) {
  float h = clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
  return mix(b, a, h) - k * h * (1.0 - h);
}

float map(vec3 p) {
  float ground = p.y + 1.0;
  float blob = smoothUnion(sdSphere(p - vec3(-0.7, 0.0, 0.0), 0.65),
                           sdBox(p - vec3(0.6, -0.25, 0.2), vec3(0.4)), 0.3);
  float ring = sdTorus(p - vec3(0.0, -0.6, -1.2), vec2(0.8, 0.15));
  return min(ground, min(blob, ring));
}

vec3 calcNormal(vec3 p) {
  const float e = 0.001;
  return normalize(vec3(map(p + vec3(e, 0.0, 0.0)) - map(p - vec3(e, 0.0, 0.0)),
                        map(p + vec3(0.0, e, 0.0)) - map(p - vec3(0.0, e, 0.0)),
                        map(p + vec3(0.0, 0.0, e)) - map(p - vec3(0.0, 0.0, e))));
}

// Distance along the ray to the first surface, or tMax when it hits nothing.
float march(vec3 origin, vec3 direction, float tMax) {
  float t = 0.0;
  for (int i = 0; i < 128; i++) {
    float d = map(origin + direction * t);
    if (d < 0.0005 * t) break;
    t += d;
    if (t > tMax) return tMax;
  }
  return t;
}

// 1 in full light, towards 0 in the shadow; k sets how soft the penumbra is.
float softShadow(vec3 origin, vec3 direction, float tMin, float tMax, float k) {
  float light = 1.0;
  float t = tMin;
  for (int i = 0; i < 64; i++) {
    float h = map(origin + direction * t);
    light = min(light, k * h / t);
    t += clamp(h, 0.02, 0.25);
    if (light < 0.002 || t > tMax) break;
  }
  return clamp(light, 0.0, 1.0);
}

void main() {
  vec2 uv = (2.0 * gl_FragCoord.xy - uResolution) / uResolution.y;
  float angle = 0.4 + 0.1 * uTime;
  vec3 origin = vec3(4.0 * sin(angle), 1.2, 4.0 * cos(angle));
  vec3 forward = normalize(vec3(0.0, -0.2, 0.0) - origin);
  vec3 right = normalize(cross(forward, vec3(0.0, 1.0, 0.0)));
  vec3 up = cross(right, forward);
  vec3 direction = normalize(uv.x * right + uv.y * up + 1.8 * forward);

  const float tMax = 20.0;
  float t = march(origin, direction, tMax);
  vec3 sky = vec3(0.55, 0.7, 0.9) - 0.3 * direction.y;
  vec3 color = sky;
  if (t < tMax) {
    vec3 p = origin + direction * t;
    vec3 n = calcNormal(p);
    vec3 toLight = normalize(vec3(0.6, 0.8, 0.4));
    float diffuse = max(dot(n, toLight), 0.0);
    float shadow = diffuse > 0.0 ? softShadow(p + n * 0.002, toLight, 0.02, 6.0, 12.0) : 0.0;
    vec3 albedo = p.y < -0.99 ? vec3(0.4 + 0.3 * mod(floor(p.x) + floor(p.z), 2.0)) : vec3(0.85, 0.45, 0.3);
    color = albedo * (0.15 + 0.85 * diffuse * shadow) + 0.1 * sky * (0.5 + 0.5 * n.y);
    color = mix(color, sky, 1.0 - exp(-0.01 * t * t));
  }
  fragColor = vec4(pow(color, vec3(1.0 / 2.2)), 1.0);
}
