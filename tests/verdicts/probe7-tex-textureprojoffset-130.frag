// textureProjOffset(sampler2D, vec3, ivec2). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler2D s;
void main() {
    gl_FragColor = textureProjOffset(s, vec3(0.5, 0.5, 1.0), ivec2(1));
}
