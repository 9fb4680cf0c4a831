// texelFetch(sampler2DMS, ivec2) without the sample argument has no overload. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `texelFetch(sampler2DMS, ivec2)'; candidates are:
#version 150
out vec4 c;
uniform sampler2DMS s;
void main() {
    c = texelFetch(s, ivec2(0));
}
