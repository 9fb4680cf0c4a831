// A fragment shader output block (GLSL 1.50 §4.3.7: no output blocks in FS; error).
// mesa: reject: 0:4(1): error: `out' interface block is not allowed for a fragment shader
#version 150
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
