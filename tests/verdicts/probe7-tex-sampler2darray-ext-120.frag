// GL_EXT_texture_array brings sampler2DArray and texture2DArray to 1.20. EXT_texture_array "Modifications to the OpenGL Shading Language"
// mesa: accept
#version 120
#extension GL_EXT_texture_array : require
uniform sampler2DArray s;
void main() {
    gl_FragColor = texture2DArray(s, vec3(0.5, 0.5, 0.0));
}
