// The fragment shader declares gl_ClipDistance with a size (GLSL 1.30 §7.2).
// mesa: accept
#version 130
in float gl_ClipDistance[2];
void main() {
    gl_FragColor = vec4(gl_ClipDistance[1], 0.0, 0.0, 1.0);
}
