// GL_ARB_texture_cube_map_array brings samplerCubeArray to 3.30. ARB_texture_cube_map_array
// mesa: accept
#version 330
#extension GL_ARB_texture_cube_map_array : require
out vec4 c;
uniform samplerCubeArray s;
void main() {
    c = texture(s, vec4(0.0, 0.0, 1.0, 0.0));
}
