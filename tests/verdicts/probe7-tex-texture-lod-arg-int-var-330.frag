// textureLod with an int variable as lod (implicit int-to-float conversion). GLSL 3.30 §4.1.10 "Implicit Conversions"
// mesa: accept
#version 330
out vec4 c;
uniform sampler2D s;
uniform int l;
void main() {
    c = textureLod(s, vec2(0.5), l);
}
