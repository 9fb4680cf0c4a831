// GL_ARB_shader_texture_lod's shadow2DGradARB(sampler2DShadow, vec3, vec2, vec2). ARB_shader_texture_lod
// mesa: accept
#version 120
#extension GL_ARB_shader_texture_lod : require
uniform sampler2DShadow s;
void main() {
    gl_FragColor = shadow2DGradARB(s, vec3(0.5), vec2(0.01), vec2(0.01));
}
