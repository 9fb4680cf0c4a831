// texture2DProj(sampler2D, vec4, float bias). GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 110
uniform sampler2D s;
void main() {
    gl_FragColor = texture2DProj(s, vec4(0.5, 0.5, 0.0, 1.0), 0.5);
}
