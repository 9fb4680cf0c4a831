// samplerBuffer with texelFetch(samplerBuffer, int). GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 140
out vec4 c;
uniform samplerBuffer s;
void main() {
    c = texelFetch(s, 3);
}
