// GL_EXT_texture_array brings shadow1DArray(sampler1DArrayShadow, vec3) to 1.10. EXT_texture_array
// mesa: accept
#version 110
#extension GL_EXT_texture_array : require
uniform sampler1DArrayShadow s;
void main() {
    gl_FragColor = shadow1DArray(s, vec3(0.5, 0.0, 0.5));
}
