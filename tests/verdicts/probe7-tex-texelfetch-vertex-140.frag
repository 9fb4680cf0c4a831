// texelFetch in a vertex shader. GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 140
out vec4 c;
void main() {
    c = vec4(1.0);
}
