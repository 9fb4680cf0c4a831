// flat `varying` ivec2 in GLSL 1.30 (varying is deprecated but allowed; flat may qualify varying? §4.3.6).
// mesa: reject: 0:4(1): error: qualifier 'flat' cannot be applied to the deprecated storage qualifier 'varying'
#version 130
flat varying ivec2 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = ivec2(1);
}
