// textureProj(sampler2D, vec4, float bias). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler2D s;
void main() {
    gl_FragColor = textureProj(s, vec4(0.5, 0.5, 0.0, 1.0), 0.5);
}
