// A sampler2D[3] argument to a sampler2D[2] parameter has no matching function. GLSL 1.30 §6.1 "Function Definitions"
// mesa: reject: 0:7(17): error: no matching function for call to `look(sampler2D[3])'; candidates are:
#version 130
uniform sampler2D s[3];
vec4 look(sampler2D t[2]) { return texture(t[0], vec2(0.5)); }
void main() {
    gl_FragColor = look(s) + texture(s[2], vec2(0.5));
}
