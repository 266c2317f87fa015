#version 330 core
// Everything behind the camera: w < 0 for every vertex, so nothing is drawn.
layout(location = 0) in vec3 aPosition;
void main() { gl_Position = vec4(aPosition, -1.0); }
