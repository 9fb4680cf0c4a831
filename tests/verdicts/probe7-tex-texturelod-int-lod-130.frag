// textureLod with an int lod: 1.30 converts int to float. GLSL 1.30 §4.1.10 "Implicit Conversions"
// mesa: accept
#version 130
uniform sampler2D s;
void main() {
    gl_FragColor = textureLod(s, vec2(0.5), 1);
}
