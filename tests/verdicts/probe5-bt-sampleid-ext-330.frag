// gl_SampleID under GL_ARB_sample_shading in 3.30, in int arithmetic. GLSL 3.30 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 330
#extension GL_ARB_sample_shading : require
out vec4 c;
void main() {
    int k = gl_SampleID + 1;
    c = vec4(float(k));
}
