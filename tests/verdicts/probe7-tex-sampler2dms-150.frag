// sampler2DMS with texelFetch(sampler2DMS, ivec2, int sample). GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150
out vec4 c;
uniform sampler2DMS s;
void main() {
    c = texelFetch(s, ivec2(0), 1);
}
