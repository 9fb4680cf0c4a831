// shadow2D in 3.30 compatibility. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330 compatibility
uniform sampler2DShadow s;
void main() {
    gl_FragColor = shadow2D(s, vec3(0.5));
}
