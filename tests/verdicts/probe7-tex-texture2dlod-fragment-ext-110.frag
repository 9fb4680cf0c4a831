// GL_ARB_shader_texture_lod makes texture2DLod available in a 1.10 fragment shader. ARB_shader_texture_lod
// mesa: accept
#version 110
#extension GL_ARB_shader_texture_lod : require
uniform sampler2D s;
void main() {
    gl_FragColor = texture2DLod(s, vec2(0.5), 0.0);
}
