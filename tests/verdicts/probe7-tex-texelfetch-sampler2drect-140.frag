// texelFetch(sampler2DRect, ivec2) takes no lod. GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 140
out vec4 c;
uniform sampler2DRect s;
void main() {
    c = texelFetch(s, ivec2(1));
}
