// textureSize arrives in 1.30. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:7(25): error: no function with name 'textureSize'
#version 120
uniform sampler2D s;
void main() {
    gl_FragColor = vec4(1.0);
    gl_FragColor.x = float(textureSize(s, 0).x);
}
