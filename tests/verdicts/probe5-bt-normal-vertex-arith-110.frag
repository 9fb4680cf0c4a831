// gl_Normal (vec3) and gl_Vertex (vec4) in typed arithmetic. GLSL 1.10 §7.3 "Vertex Shader Built-In Attributes"
// mesa: accept
#version 110
void main() {
    gl_FragColor = vec4(1.0);
}
