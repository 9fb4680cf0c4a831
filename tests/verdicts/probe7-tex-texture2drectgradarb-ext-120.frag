// texture2DRectGradARB needs both GL_ARB_shader_texture_lod and GL_ARB_texture_rectangle. ARB_shader_texture_lod
// mesa: accept
#version 120
#extension GL_ARB_texture_rectangle : require
#extension GL_ARB_shader_texture_lod : require
uniform sampler2DRect s;
void main() {
    gl_FragColor = texture2DRectGradARB(s, vec2(1.0), vec2(0.01), vec2(0.01));
}
