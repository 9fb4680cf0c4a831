// int(gl_FrontFacing) and uint(gl_FrontFacing): bool-to-integer constructors. GLSL 1.30 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 130
void main() {
    int i = int(gl_FrontFacing);
    uint u = uint(gl_FrontFacing);
    gl_FragColor = vec4(float(i), float(u), 0.0, 1.0);
}
