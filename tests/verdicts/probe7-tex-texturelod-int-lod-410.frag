// textureLod with an int lod in 4.10. GLSL 4.10 §4.1.10 "Implicit Conversions"
// mesa: accept
#version 410
out vec4 c;
uniform sampler2D s;
void main() {
    c = textureLod(s, vec2(0.5), 1);
}
