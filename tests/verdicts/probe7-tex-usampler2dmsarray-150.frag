// usampler2DMSArray with texelFetch returns uvec4. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150
out vec4 c;
uniform usampler2DMSArray s;
void main() {
    uvec4 r = texelFetch(s, ivec3(0), 0);
    c = vec4(r);
}
