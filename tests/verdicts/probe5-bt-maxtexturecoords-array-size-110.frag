// vec4 t[gl_MaxTextureCoords] (a compatibility-profile constant from 1.40). GLSL 1.10 §7.4 "Built-In Constants"
// mesa: accept
#version 110
void main() {
    vec4 t[gl_MaxTextureCoords];
    t[0] = vec4(1.0);
    gl_FragColor = t[0];
}
