#version 300 es
// expect: accept
// WebGL 2 image processing: texelFetch at the fragment's own pixel.
precision highp float;
uniform sampler2D u_image;
out vec4 outColor;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 sum = texelFetch(u_image, p, 0) * 4.0
             - texelFetch(u_image, p + ivec2(1, 0), 0) - texelFetch(u_image, p - ivec2(1, 0), 0)
             - texelFetch(u_image, p + ivec2(0, 1), 0) - texelFetch(u_image, p - ivec2(0, 1), 0);
    outColor = vec4(sum.rgb, 1.0);
}
