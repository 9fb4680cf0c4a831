// The fragment shader's gl_ClipDistance is an input: writing it is an error.
// mesa: reject: 0:5(2): error: assignment to read-only variable 'gl_ClipDistance'
#version 130
void main() {
    gl_ClipDistance[0] = 1.0;
    gl_FragColor = vec4(1.0);
}
