// A sampler3D argument to a sampler2D parameter: no conversion between sampler types. GLSL 1.30 §6.1 "Function Definitions"
// mesa: reject: 0:7(17): error: no matching function for call to `look(sampler3D)'; candidates are:
#version 130
uniform sampler3D s;
vec4 look(sampler2D t) { return texture(t, vec2(0.5)); }
void main() {
    gl_FragColor = look(s);
}
