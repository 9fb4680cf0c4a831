// GL_EXT_texture_array brings sampler1DArray and texture1DArray to 1.10. EXT_texture_array
// mesa: accept
#version 110
#extension GL_EXT_texture_array : require
uniform sampler1DArray s;
void main() {
    gl_FragColor = texture1DArray(s, vec2(0.5, 0.0));
}
