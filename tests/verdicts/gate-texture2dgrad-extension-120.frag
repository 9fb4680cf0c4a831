// texture2DGrad (no ARB suffix) is GLSL ES's EXT_shader_texture_lod name, not desktop ARB_shader_texture_lod's. ARB_shader_texture_lod "New Built-in Functions"
// mesa: reject: 0:7(17): error: no function with name 'texture2DGrad'
#version 120
#extension GL_ARB_shader_texture_lod : enable
uniform sampler2D s;
void main() {
    gl_FragColor = texture2DGrad(s, vec2(0.5), vec2(0.1), vec2(0.1));
}
