// A bvec2 output (GLSL §4.3.4: bool types not allowed as in/out).
// mesa: reject: 0:4(1): error: illegal type for a varying variable
#version 150
flat out bvec2 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = bvec2(true);
}
