// textureGather(usampler2D, vec2, int comp) returns uvec4. GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: accept
#version 400
out vec4 c;
uniform usampler2D s;
void main() {
    uvec4 r = textureGather(s, vec2(0.5), 3);
    c = vec4(r);
}
