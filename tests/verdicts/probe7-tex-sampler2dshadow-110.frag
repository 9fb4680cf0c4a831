// sampler2DShadow with shadow2D returns vec4 in 1.10. GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 110
uniform sampler2DShadow s;
void main() {
    gl_FragColor = shadow2D(s, vec3(0.5));
}
