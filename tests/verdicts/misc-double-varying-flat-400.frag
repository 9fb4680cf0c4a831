// A flat double varying links. GLSL 4.00 §4.3.4 "Inputs"
// mesa: accept
#version 400
flat in dvec2 x;
out vec4 colour;
void main() {
    colour = vec4(float(x.y));
}
