// `gl_ClipDistance[0] = gl_MaxClipDistances;`: an int constant converted to float. GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 130
void main() {
    gl_FragColor = vec4(1.0);
}
