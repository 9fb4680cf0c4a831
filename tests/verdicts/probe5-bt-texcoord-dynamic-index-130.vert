// gl_TexCoord not redeclared, indexed by a non-constant: §7.6 needs a redeclared size. GLSL 1.30 §7.6 "Varying Variables"
// mesa: reject: 0:6(2): error: unsized array index must be constant
#version 130
void main() {
    gl_Position = vec4(0.0);
    gl_TexCoord[gl_VertexID % 2] = vec4(1.0);
}
