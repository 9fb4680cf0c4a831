// An integer fragment output `out ivec4` (GLSL 1.30 §4.3.4).
// mesa: accept
#version 330
out ivec4 o;
void main() {
    o = ivec4(1);
}
