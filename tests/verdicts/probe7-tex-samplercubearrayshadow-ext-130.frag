// GL_ARB_texture_cube_map_array brings samplerCubeArrayShadow to 1.30. ARB_texture_cube_map_array
// mesa: accept
#version 130
#extension GL_ARB_texture_cube_map_array : require
uniform samplerCubeArrayShadow s;
void main() {
    gl_FragColor = vec4(texture(s, vec4(0.0, 0.0, 1.0, 0.0), 0.5));
}
