// gl_ClipDistance read without a declaration, the vertex shader writing none (undefined values).
// mesa: accept
#version 130
void main() {
    gl_FragColor = vec4(gl_ClipDistance[2], 0.0, 0.0, 1.0);
}
