#version 330 core
// Every vertex lands at w = 0, w = 1e-30, behind the camera (w < 0) or at NaN: clipping in
// homogeneous space must keep all of them away from the divide.
layout(location = 0) in vec3 aPosition;
uniform float uTime;
void main() {
  float zero = uTime * 0.0;
  int kind = gl_VertexID % 4;
  if (kind == 0) gl_Position = vec4(aPosition, zero);
  else if (kind == 1) gl_Position = vec4(aPosition, 1e-30);
  else if (kind == 2) gl_Position = vec4(aPosition.xy, 2.0, -1.0);
  else gl_Position = vec4(aPosition, zero / zero);
}
