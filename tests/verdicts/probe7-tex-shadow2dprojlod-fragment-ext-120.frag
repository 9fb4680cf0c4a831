// GL_ARB_shader_texture_lod makes shadow2DProjLod available in a fragment shader. ARB_shader_texture_lod
// mesa: accept
#version 120
#extension GL_ARB_shader_texture_lod : require
uniform sampler2DShadow s;
void main() {
    gl_FragColor = shadow2DProjLod(s, vec4(0.5, 0.5, 0.5, 1.0), 0.0);
}
