#version 330 core
// 40 samplers: more texture units than any desktop GPU has (32).
uniform sampler2D uTextures[40];
in vec2 vUv;
out vec4 color;
void main() {
  color = vec4(0.0);
  color += texture(uTextures[0], vUv);
  color += texture(uTextures[1], vUv);
  color += texture(uTextures[2], vUv);
  color += texture(uTextures[3], vUv);
  color += texture(uTextures[4], vUv);
  color += texture(uTextures[5], vUv);
  color += texture(uTextures[6], vUv);
  color += texture(uTextures[7], vUv);
  color += texture(uTextures[8], vUv);
  color += texture(uTextures[9], vUv);
  color += texture(uTextures[10], vUv);
  color += texture(uTextures[11], vUv);
  color += texture(uTextures[12], vUv);
  color += texture(uTextures[13], vUv);
  color += texture(uTextures[14], vUv);
  color += texture(uTextures[15], vUv);
  color += texture(uTextures[16], vUv);
  color += texture(uTextures[17], vUv);
  color += texture(uTextures[18], vUv);
  color += texture(uTextures[19], vUv);
  color += texture(uTextures[20], vUv);
  color += texture(uTextures[21], vUv);
  color += texture(uTextures[22], vUv);
  color += texture(uTextures[23], vUv);
  color += texture(uTextures[24], vUv);
  color += texture(uTextures[25], vUv);
  color += texture(uTextures[26], vUv);
  color += texture(uTextures[27], vUv);
  color += texture(uTextures[28], vUv);
  color += texture(uTextures[29], vUv);
  color += texture(uTextures[30], vUv);
  color += texture(uTextures[31], vUv);
  color += texture(uTextures[32], vUv);
  color += texture(uTextures[33], vUv);
  color += texture(uTextures[34], vUv);
  color += texture(uTextures[35], vUv);
  color += texture(uTextures[36], vUv);
  color += texture(uTextures[37], vUv);
  color += texture(uTextures[38], vUv);
  color += texture(uTextures[39], vUv);
}
