// An implicitly sized array is indexed only with constant integral expressions (GLSL 1.30 §4.1.9).
// mesa: reject: 0:6(22): error: unsized array index must be constant
#version 130
uniform int i;
void main() {
    gl_FragColor = vec4(gl_ClipDistance[i], 0.0, 0.0, 1.0);
}
