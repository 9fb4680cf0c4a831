// A flat double varying links. GLSL 4.00 §4.3.4 "Inputs"
// mesa: accept
#version 400
in vec4 p;
flat out dvec2 x;
void main() {
    x = dvec2(p.xy);
    gl_Position = p;
}
