#version 400 core
out vec4 color;
uniform double uScale;
void main() {
  double d = uScale * 2.0lf;
  color = vec4(float(d));
}
