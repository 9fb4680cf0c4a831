// gl_TexCoord not redeclared, indexed by a non-constant in the fragment shader. GLSL 1.30 §7.6 "Varying Variables"
// mesa: reject: 0:5(17): error: unsized array index must be constant
#version 130
void main() {
    gl_FragColor = gl_TexCoord[int(gl_FragCoord.x) % 2];
}
