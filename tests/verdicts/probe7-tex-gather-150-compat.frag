// textureGather in 1.50 compatibility without an extension (it comes with 4.00). GLSL 4.00 §8.9.3 "Texture Gather Instructions"
// mesa: reject: 0:6(17): error: no function with name 'textureGather'
#version 150 compatibility
uniform sampler2D s;
void main() {
    gl_FragColor = textureGather(s, vec2(0.5));
}
