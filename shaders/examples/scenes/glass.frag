// A see-through Blinn-Phong surface for still_life.toml: the same lighting as phong.frag, but
// the alpha written is uOpacity, which the object's `blend = "alpha"` uses to mix this colour
// with what is already in the image: result = alpha * this + (1 - alpha) * behind.
#version 330 core

in vec3 vViewPosition;
in vec3 vNormal;
in vec3 vColor;

uniform vec3 uLightDir;    // direction TOWARD the light, view space
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform float uShininess;
uniform float uOpacity;    // set in the scene file: not one pipette feeds by itself

out vec4 fragColor;

void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;  // the inside of the ring shows through: light it as well
  vec3 l = normalize(uLightDir);
  vec3 v = normalize(-vViewPosition);
  vec3 h = normalize(l + v);
  float diffuse = max(dot(n, l), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), uShininess) : 0.0;
  vec3 color = vColor * (uAmbient + uLightColor * diffuse) + uLightColor * specular;
  fragColor = vec4(color, uOpacity);
}
