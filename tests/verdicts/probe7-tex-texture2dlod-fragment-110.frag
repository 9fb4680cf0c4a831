// texture2DLod in a 1.10 fragment shader: the Lod built-ins are vertex-only. GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(17): error: no function with name 'texture2DLod'
#version 110
uniform sampler2D s;
void main() {
    gl_FragColor = texture2DLod(s, vec2(0.5), 0.0);
}
