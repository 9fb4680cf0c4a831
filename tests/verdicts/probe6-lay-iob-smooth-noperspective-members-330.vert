// `smooth` and `noperspective` members of an interface block. GLSL 3.30 §4.3.7, §4.3.9
// mesa: accept
#version 330
out V { smooth vec4 a; noperspective vec4 b; } vout;
void main() { vout.a = vec4(1.0); vout.b = vec4(0.5); gl_Position = vec4(0.0); }
