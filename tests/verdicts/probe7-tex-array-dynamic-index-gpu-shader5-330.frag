// GL_ARB_gpu_shader5 allows sampler arrays indexed with dynamically uniform expressions in 3.30. ARB_gpu_shader5
// mesa: accept
#version 330
#extension GL_ARB_gpu_shader5 : require
out vec4 c;
uniform sampler2D s[2];
uniform int i;
void main() {
    c = texture(s[i], vec2(0.5));
}
