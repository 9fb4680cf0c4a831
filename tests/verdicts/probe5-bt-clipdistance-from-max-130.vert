// `gl_ClipDistance[0] = gl_MaxClipDistances;`: an int constant converted to float. GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 130
out float gl_ClipDistance[1];
void main() {
    gl_Position = vec4(0.0);
    gl_ClipDistance[0] = gl_MaxClipDistances;
}
