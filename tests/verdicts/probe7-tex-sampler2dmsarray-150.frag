// sampler2DMSArray with texelFetch(sampler2DMSArray, ivec3, int sample). GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150
out vec4 c;
uniform sampler2DMSArray s;
void main() {
    c = texelFetch(s, ivec3(0), 1);
}
