// gl_FragData[1] written with a constant index (GLSL §7.2).
// mesa: accept
#version 130
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
