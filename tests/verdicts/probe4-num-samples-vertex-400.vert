// gl_NumSamples is a built-in uniform of GLSL 4.00; Mesa declares it in every stage.
// mesa: accept
#version 400
out float n;
void main() {
    n = float(gl_NumSamples);
    gl_Position = vec4(0.0);
}
