// textureGradOffset(sampler2DArray, vec3, vec2, vec2, ivec2). GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330
out vec4 c;
uniform sampler2DArray s;
void main() {
    c = textureGradOffset(s, vec3(0.5, 0.5, 1.0), vec2(0.01), vec2(0.01), ivec2(1));
}
