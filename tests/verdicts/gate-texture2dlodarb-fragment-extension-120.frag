// There is no texture2DLodARB: ARB_shader_texture_lod makes texture2DLod itself available in the fragment stage. ARB_shader_texture_lod "New Built-in Functions"
// mesa: reject: 0:7(17): error: no function with name 'texture2DLodARB'
#version 120
#extension GL_ARB_shader_texture_lod : enable
uniform sampler2D s;
void main() {
    gl_FragColor = texture2DLodARB(s, vec2(0.5), 0.0);
}
