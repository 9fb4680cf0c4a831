// textureProjGrad(sampler2D, vec3, vec2, vec2). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler2D s;
void main() {
    gl_FragColor = textureProjGrad(s, vec3(0.5, 0.5, 1.0), vec2(0.01), vec2(0.01));
}
