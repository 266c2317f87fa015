#version 450 core
layout(binding = 0, rgba8) uniform writeonly image2D uImage;
out vec4 color;
void main() {
  imageStore(uImage, ivec2(gl_FragCoord.xy), vec4(1.0));
  color = vec4(1.0);
}
