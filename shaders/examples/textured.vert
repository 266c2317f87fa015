// Texture mapping, vertex stage: besides the usual position and normal, every vertex carries
// a texture coordinate (u, v) from the mesh (the OBJ file's `vt` lines). It is passed on
// unchanged; the rasterizer interpolates it, so each fragment knows where it is on the image.
#version 330 core

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 3) in vec2 aTexCoord;  // (0, 0) is the image's bottom-left, (1, 1) its top-right

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vNormal;
out vec2 vTexCoord;

void main() {
  vNormal = uNormalMatrix * aNormal;
  vTexCoord = aTexCoord;
  gl_Position = uProjection * uModelView * vec4(aPosition, 1.0);
}
