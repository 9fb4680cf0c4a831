// gl_ClipDistance redeclared with 2 elements in both stages; the fragment shader reads it as a float array. GLSL 1.30 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 130
out float gl_ClipDistance[2];
void main() {
    gl_Position = vec4(0.0);
    gl_ClipDistance[0] = 0.5;
    gl_ClipDistance[1] = float(gl_VertexID);
}
