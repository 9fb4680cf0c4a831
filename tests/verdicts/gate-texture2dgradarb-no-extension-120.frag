// ARB_shader_texture_lod's texture2DGradARB exists only where the extension is enabled. ARB_shader_texture_lod "Overview"
// mesa: reject: 0:6(17): error: no function with name 'texture2DGradARB'
#version 120
uniform sampler2D s;
void main() {
    gl_FragColor = texture2DGradARB(s, vec2(0.5), vec2(0.1), vec2(0.1));
}
