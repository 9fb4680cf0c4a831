// GL_EXT_texture_array brings shadow2DArray(sampler2DArrayShadow, vec4) to 1.20. EXT_texture_array
// mesa: accept
#version 120
#extension GL_EXT_texture_array : require
uniform sampler2DArrayShadow s;
void main() {
    gl_FragColor = shadow2DArray(s, vec4(0.5, 0.5, 0.0, 0.5));
}
