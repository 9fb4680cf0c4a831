// GL_ARB_shader_texture_lod's texture2DProjGradARB(sampler2D, vec4, vec2, vec2). ARB_shader_texture_lod
// mesa: accept
#version 120
#extension GL_ARB_shader_texture_lod : require
uniform sampler2D s;
void main() {
    gl_FragColor = texture2DProjGradARB(s, vec4(0.5, 0.5, 0.0, 1.0), vec2(0.01), vec2(0.01));
}
