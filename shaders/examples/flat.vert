// Flat shading, vertex stage: transform the vertex and pass on, un-interpolated, the colour of
// the triangle's provoking (last) vertex. The lighting itself happens per fragment, with the
// triangle's own normal, so every pixel of a triangle gets the same colour.
#version 330 core

layout(location = 0) in vec3 aPosition;  // model space
layout(location = 2) in vec3 aColor;     // the object's colour at this vertex

uniform mat4 uModelView;   // model space -> view (camera) space
uniform mat4 uProjection;  // view space -> clip space

out vec3 vViewPosition;    // interpolated: the fragment's position in view space
flat out vec3 vColor;      // `flat`: taken from the provoking vertex, not interpolated

void main() {
  vec4 viewPosition = uModelView * vec4(aPosition, 1.0);
  vViewPosition = viewPosition.xyz;
  vColor = aColor;
  gl_Position = uProjection * viewPosition;
}
