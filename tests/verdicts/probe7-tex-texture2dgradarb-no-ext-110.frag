// texture2DGradARB without enabling GL_ARB_shader_texture_lod. ARB_shader_texture_lod
// mesa: reject: 0:6(17): error: no function with name 'texture2DGradARB'
#version 110
uniform sampler2D s;
void main() {
    gl_FragColor = texture2DGradARB(s, vec2(0.5), vec2(0.01), vec2(0.01));
}
