// The precision qualifier after the storage qualifier, as GLSL 3.30 orders them. GLSL 3.30 §4.7 "Order of Qualification"
// mesa: accept
#version 330
uniform highp vec4 u;
out vec4 colour;
void main() {
    colour = u;
}
