// isampler2DMS with texelFetch returns ivec4. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150
out vec4 c;
uniform isampler2DMS s;
void main() {
    ivec4 r = texelFetch(s, ivec2(0), 0);
    c = vec4(r);
}
