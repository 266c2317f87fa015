// Gouraud shading, vertex stage: Blinn-Phong lighting is computed here, once per vertex; the
// rasterizer then interpolates the resulting colour across the triangle. Highlights that fall
// between vertices are lost or smeared: compare with phong.frag.
#version 330 core

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;  // inverse transpose of uModelView's upper 3x3: normals to view space
uniform vec3 uLightDir;      // direction TOWARD the light, view space
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform float uShininess;    // Blinn-Phong exponent: larger = smaller, sharper highlight

out vec3 vColor;             // interpolated (smooth) across the triangle

void main() {
  vec4 viewPosition = uModelView * vec4(aPosition, 1.0);
  vec3 n = normalize(uNormalMatrix * aNormal);
  vec3 l = normalize(uLightDir);
  vec3 v = normalize(-viewPosition.xyz);  // toward the camera, which sits at the view-space origin
  vec3 h = normalize(l + v);              // Blinn's half vector
  float diffuse = max(dot(n, l), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), uShininess) : 0.0;
  vColor = aColor * (uAmbient + uLightColor * diffuse) + uLightColor * specular;
  gl_Position = uProjection * viewPosition;
}
