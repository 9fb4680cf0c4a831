// texture3D in 1.40: deprecated in 1.30 and gone from the 1.40 spec, though Mesa keeps the 1.x names in core shaders until 4.20. GLSL 1.40 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 140
out vec4 c;
uniform sampler3D s;
void main() {
    c = texture3D(s, vec3(0.5));
}
