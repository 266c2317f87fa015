#version 130
uniform sampler2D tex;
in vec2 vUv;
flat in uint vId;
out vec4 color;
void main()
{
    switch (vId) {
    case 0u: color = texture(tex, vUv); break;
    default: color = vec4(float(vId) / 3.0);
    }
}
