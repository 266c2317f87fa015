// Benchmark: the vertex stage of the full-screen scenes (raymarch, fbm, lights): two triangles
// covering clip space, so every pixel runs the fragment shader once.
// Used by pipette-bench (bench/bench_scenes.cpp).
#version 330 core

layout(location = 0) in vec3 aPosition;

void main() { gl_Position = vec4(aPosition, 1.0); }
