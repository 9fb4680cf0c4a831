// shadow2D in 1.30 (deprecated, still there). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform sampler2DShadow s;
void main() {
    gl_FragColor = shadow2D(s, vec3(0.5));
}
