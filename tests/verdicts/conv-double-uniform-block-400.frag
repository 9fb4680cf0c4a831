// Doubles in a uniform block (std140: a dvec3 aligns to 32). GLSL 4.00 §4.3.7 "Interface Blocks"
// mesa: accept
#version 400
layout(std140) uniform Block {
    double scale;
    dvec3 offset;
    dmat3 basis;
};
out vec4 colour;
void main() {
    colour = vec4(vec3(basis * offset * scale), 1.0);
}
