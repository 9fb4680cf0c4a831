// gl_ClipDistance written without a declaration (implicitly sized, GLSL 1.30 §7.1).
// mesa: accept
#version 130
void main() {
    gl_Position = vec4(0.0);
    gl_ClipDistance[0] = 1.0;
    gl_ClipDistance[1] = 0.5;
}
