// texture2DProj(sampler2D, vec3). GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 110
uniform sampler2D s;
void main() {
    gl_FragColor = texture2DProj(s, vec3(0.5, 0.5, 1.0));
}
