// The fragment shader assigns to a varying (§4.3.6: read-only in FS; error).
// mesa: reject: 0:6(18): error: assignment to read-only variable 'v'
#version 110
varying vec4 v;
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
    v = vec4(1.0);
}
