// shadow2DProj(sampler2DShadow, vec4). GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 110
uniform sampler2DShadow s;
void main() {
    gl_FragColor = shadow2DProj(s, vec4(0.5, 0.5, 0.5, 1.0));
}
