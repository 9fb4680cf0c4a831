// usamplerBuffer with texelFetch returns uvec4. GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 140
out vec4 c;
uniform usamplerBuffer s;
void main() {
    uvec4 r = texelFetch(s, 3);
    c = vec4(r);
}
