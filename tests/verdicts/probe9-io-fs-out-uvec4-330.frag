// An unsigned fragment output `out uvec4` (GLSL 1.30 §4.3.4).
// mesa: accept
#version 330
out uvec4 o;
void main() {
    o = uvec4(1u);
}
