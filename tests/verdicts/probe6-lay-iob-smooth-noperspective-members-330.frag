// `smooth` and `noperspective` members of an interface block. GLSL 3.30 §4.3.7, §4.3.9
// mesa: accept
#version 330
in V { smooth vec4 a; noperspective vec4 b; } vin;
out vec4 color;
void main() { color = vin.a + vin.b; }
