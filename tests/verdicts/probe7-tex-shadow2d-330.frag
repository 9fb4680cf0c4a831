// shadow2D in 3.30 core: a compatibility-profile name, though Mesa keeps the 1.x names in core shaders until 4.20. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330
out vec4 c;
uniform sampler2DShadow s;
void main() {
    c = shadow2D(s, vec3(0.5));
}
