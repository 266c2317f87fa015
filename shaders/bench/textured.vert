// Benchmark: the textured scene's vertex stage. A large floor (y = 0) seen from above at an
// angle fills the screen; the texture repeats every unit, so the far half of the image is
// minified through many mip levels (trilinear filtering blends two of them). The tangent frame
// of a floor is constant: T = +x, B = -z, N = +y in world space, taken to view space here.
// Used by pipette-bench (bench/pipette_bench.cpp).
#version 330 core

layout(location = 0) in vec3 aPosition;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vViewPosition;
out vec2 vTexCoord;
out vec3 vTangent;
out vec3 vBitangent;
out vec3 vNormal;

void main() {
  vec4 viewPosition = uModelView * vec4(aPosition, 1.0);
  vViewPosition = viewPosition.xyz;
  vTexCoord = aPosition.xz;
  vTangent = uNormalMatrix * vec3(1.0, 0.0, 0.0);
  vBitangent = uNormalMatrix * vec3(0.0, 0.0, -1.0);
  vNormal = uNormalMatrix * vec3(0.0, 1.0, 0.0);
  gl_Position = uProjection * viewPosition;
}
