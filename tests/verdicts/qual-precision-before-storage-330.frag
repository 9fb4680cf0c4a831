// Before GLSL 4.20 the precision qualifier comes after the storage qualifier. GLSL 3.30 §4.7 "Order of Qualification"
// mesa: reject: 0:4(1): error: precision qualifiers must come last
#version 330
highp uniform vec4 u;
out vec4 colour;
void main() {
    colour = u;
}
