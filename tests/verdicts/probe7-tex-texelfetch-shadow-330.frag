// There is no texelFetch for shadow samplers. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(11): error: no matching function for call to `texelFetch(sampler2DShadow, ivec2, int)'; candidates are:
#version 330
out vec4 c;
uniform sampler2DShadow s;
void main() {
    c = vec4(texelFetch(s, ivec2(0), 0));
}
