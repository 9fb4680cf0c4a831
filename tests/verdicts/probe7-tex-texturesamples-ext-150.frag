// GL_ARB_shader_texture_image_samples brings textureSamples. ARB_shader_texture_image_samples
// mesa: accept
#version 150
#extension GL_ARB_shader_texture_image_samples : require
out vec4 c;
uniform sampler2DMS s;
void main() {
    int n = textureSamples(s);
    c = vec4(float(n));
}
