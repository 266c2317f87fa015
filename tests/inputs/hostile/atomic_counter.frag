#version 450 core
layout(binding = 0) uniform atomic_uint uCount;
out vec4 color;
void main() {
  uint n = atomicCounterIncrement(uCount);
  color = vec4(float(n));
}
