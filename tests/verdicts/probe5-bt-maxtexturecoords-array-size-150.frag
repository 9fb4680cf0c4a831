// vec4 t[gl_MaxTextureCoords] (a compatibility-profile constant from 1.40). GLSL 1.50 §7.4 "Built-In Constants"
// mesa: reject: 0:6(9): error: `gl_MaxTextureCoords' undeclared
#version 150
out vec4 c;
void main() {
    vec4 t[gl_MaxTextureCoords];
    t[0] = vec4(1.0);
    c = t[0];
}
