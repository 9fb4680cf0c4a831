// gl_FragData[0] written together with a user `out vec4` (error).
// mesa: reject: 0:0(0): error: fragment shader writes to both `gl_FragData' and `o'
#version 330 compatibility
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
