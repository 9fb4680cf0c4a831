// `const float k = 1.0 / 0.0;`: float division by zero in a constant expression (GLSL §4.1.4: the result is unspecified, IEEE gives infinity)
// mesa: accept
#version 400
out vec4 c;
const float k = 1.0 / 0.0;
void main() { c = vec4(k > 1.0 ? 0.5 : 0.25); }
