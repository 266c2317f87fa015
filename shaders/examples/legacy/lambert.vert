// Lambert in legacy GLSL 1.20 (the fixed-function era): the matrices, the attributes and the
// colour output are built-ins (gl_ModelViewProjectionMatrix, gl_Normal, gl_FrontColor, ...).
#version 120

uniform vec3 lightDir;  // direction TOWARD the light, eye space

void main() {
  vec3 n = normalize(gl_NormalMatrix * gl_Normal);
  float diffuse = max(dot(n, normalize(lightDir)), 0.0);
  gl_FrontColor = vec4(gl_Color.rgb * (0.2 + 0.8 * diffuse), gl_Color.a);
  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
