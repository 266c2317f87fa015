// Environment mapping, vertex stage: the reflection is looked up by a direction in WORLD
// space (the cube map is fixed to the world, not to the camera), so this stage passes the
// world-space position and normal on.
#version 330 core

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uViewProjection;

out vec3 vWorldPosition;
out vec3 vWorldNormal;

void main() {
  vec4 world = uModel * vec4(aPosition, 1.0);
  vWorldPosition = world.xyz;
  vWorldNormal = mat3(uModel) * aNormal;  // fine while the model is scaled the same on every axis
  gl_Position = uViewProjection * world;
}
