// GL_ARB_shader_texture_lod's textureCubeGradARB(samplerCube, vec3, vec3, vec3). ARB_shader_texture_lod
// mesa: accept
#version 110
#extension GL_ARB_shader_texture_lod : require
uniform samplerCube s;
void main() {
    gl_FragColor = textureCubeGradARB(s, vec3(0.0, 0.0, 1.0), vec3(0.01), vec3(0.01));
}
