// gl_FragData[1] written with a constant index (GLSL §7.2).
// mesa: accept
#version 130
void main() {
    gl_FragData[0] = vec4(1.0);
    gl_FragData[1] = vec4(0.5);
}
