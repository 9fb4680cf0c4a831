// A bvec2 output (GLSL §4.3.4: bool types not allowed as in/out).
// mesa: reject: 0:4(1): error: illegal type for a varying variable
#version 150
flat in bvec2 v;
out vec4 fragColor;
void main() {
    fragColor = v.x ? vec4(1.0) : vec4(0.0);
}
