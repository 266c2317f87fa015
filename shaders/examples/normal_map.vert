// Normal mapping, vertex stage: builds the tangent frame (TBN) in which the normal map's
// vectors are written. T points along +u on the surface, B along +v, N is the normal; pipette
// computes T per vertex from the texture coordinates when it loads the mesh (aTangent.w = +1
// or -1 says whether B = cross(N, T) or its opposite, for mirrored UVs).
#version 330 core

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 3) in vec2 aTexCoord;
layout(location = 4) in vec4 aTangent;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vViewPosition;
out vec2 vTexCoord;
out vec3 vTangent;    // all three in view space, like the light direction
out vec3 vBitangent;
out vec3 vNormal;

void main() {
  vec4 viewPosition = uModelView * vec4(aPosition, 1.0);
  vViewPosition = viewPosition.xyz;
  vTexCoord = aTexCoord;
  vNormal = normalize(uNormalMatrix * aNormal);
  // A tangent lies in the surface, so it moves with the model-view matrix itself.
  vTangent = normalize(mat3(uModelView) * aTangent.xyz);
  vBitangent = cross(vNormal, vTangent) * aTangent.w;
  gl_Position = uProjection * viewPosition;
}
