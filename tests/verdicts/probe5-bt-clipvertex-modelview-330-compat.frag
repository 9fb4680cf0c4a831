// gl_ClipVertex (compatibility) written from gl_ModelViewMatrix * gl_Vertex. GLSL 3.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 330 compatibility
void main() {
    gl_FragColor = vec4(1.0);
}
