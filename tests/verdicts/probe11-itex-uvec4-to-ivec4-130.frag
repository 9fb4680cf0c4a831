// the uvec4 of texture on usampler2D does not convert to ivec4. GLSL 1.30 §4.1.10
// mesa: reject: 0:7(15): error: initializer of type uvec4 cannot be assigned to variable of type ivec4
#version 130
uniform usampler2D s;
in vec2 q;
out vec4 c;
void main() { ivec4 t = texture(s, q); c = vec4(t); }
