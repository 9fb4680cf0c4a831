// GL_EXT_texture_array's texture2DArray in a 1.30 shader that enables the extension. EXT_texture_array
// mesa: accept
#version 130
#extension GL_EXT_texture_array : require
uniform sampler2DArray s;
void main() {
    gl_FragColor = texture2DArray(s, vec3(0.5, 0.5, 0.0));
}
