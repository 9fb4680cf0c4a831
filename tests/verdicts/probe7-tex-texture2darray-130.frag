// texture2DArray is an EXT_texture_array name, not a 1.30 built-in (1.30 has texture(sampler2DArray, vec3)). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no function with name 'texture2DArray'
#version 130
uniform sampler2DArray s;
void main() {
    gl_FragColor = texture2DArray(s, vec3(0.5, 0.5, 0.0));
}
