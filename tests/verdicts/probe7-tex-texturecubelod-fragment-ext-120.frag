// GL_ARB_shader_texture_lod makes textureCubeLod available in a fragment shader. ARB_shader_texture_lod
// mesa: accept
#version 120
#extension GL_ARB_shader_texture_lod : require
uniform samplerCube s;
void main() {
    gl_FragColor = textureCubeLod(s, vec3(0.0, 0.0, 1.0), 1.0);
}
