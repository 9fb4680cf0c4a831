// A precision statement may appear in a function body (desktop GL ignores it). GLSL 1.30 §4.5.3 "Default Precision Qualifiers"
// mesa: accept
#version 130
out vec4 colour;
void main() {
    precision highp float;
    colour = vec4(0.5);
}
