// gl_ClipDistance read without a declaration (GLSL 1.30 §7.2: sized implicitly or explicitly).
// mesa: accept
#version 130
void main() {
    gl_FragColor = vec4(gl_ClipDistance[0], gl_ClipDistance[1], 0.0, 1.0);
}
