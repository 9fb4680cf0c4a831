// gl_FragCoord is read-only: assigning to gl_FragCoord.x is an error. GLSL 3.30 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:6(2): error: assignment to read-only variable 'gl_FragCoord'
#version 330
out vec4 c;
void main() {
    gl_FragCoord.x = 1.0;
    c = vec4(1.0);
}
