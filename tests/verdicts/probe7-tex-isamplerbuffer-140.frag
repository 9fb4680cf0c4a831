// isamplerBuffer with texelFetch returns ivec4. GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 140
out vec4 c;
uniform isamplerBuffer s;
void main() {
    ivec4 r = texelFetch(s, 3);
    c = vec4(r);
}
