// textureLodOffset(sampler2D, vec2, float, ivec2). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler2D s;
void main() {
    gl_FragColor = textureLodOffset(s, vec2(0.5), 0.0, ivec2(1));
}
