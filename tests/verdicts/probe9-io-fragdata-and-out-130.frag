// gl_FragData[0] written together with a user `out vec4` (error).
// mesa: reject: 0:0(0): error: fragment shader writes to both `gl_FragData' and `o'
#version 130
out vec4 o;
void main() {
    gl_FragData[0] = vec4(1.0);
    o = vec4(0.5);
}
