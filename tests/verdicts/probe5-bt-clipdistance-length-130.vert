// gl_ClipDistance.length() of a redeclared gl_ClipDistance[3], in int arithmetic. GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: accept
#version 130
out float gl_ClipDistance[3];
void main() {
    gl_Position = vec4(0.0);
    int n = gl_ClipDistance.length() * 2;
    gl_ClipDistance[0] = float(n);
    gl_ClipDistance[1] = 0.0;
    gl_ClipDistance[2] = 0.0;
}
