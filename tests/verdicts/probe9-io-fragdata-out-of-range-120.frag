// gl_FragData[8] with a constant index (≥ gl_MaxDrawBuffers; error).
// mesa: reject: 0:5(2): error: array index must be < 8
#version 120
void main() {
    gl_FragData[8] = vec4(1.0);
}
