// texelFetch(samplerBuffer, float): the coordinate is int and float does not convert to int. GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(6): error: no matching function for call to `texelFetch(samplerBuffer, float)'; candidates are:
#version 140
out vec4 c;
uniform samplerBuffer s;
void main() {
    c = texelFetch(s, 3.0);
}
