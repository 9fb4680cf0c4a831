// A precision qualifier on a parameter (desktop GL ignores it). GLSL 3.30 §4.5.2 "Precision Qualifiers"
// mesa: accept
#version 330
out vec4 colour;
float f(highp float x) { return x; }
void main() {
    colour = vec4(f(1.0));
}
