// ARB_shader_texture_lod's texture2DGradARB, with the extension enabled. ARB_shader_texture_lod "New Built-in Functions"
// mesa: accept
#version 120
#extension GL_ARB_shader_texture_lod : enable
uniform sampler2D s;
void main() {
    gl_FragColor = texture2DGradARB(s, vec2(0.5), vec2(0.1), vec2(0.1));
}
