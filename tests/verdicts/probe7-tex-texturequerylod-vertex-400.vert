// textureQueryLod is available only in fragment shaders. GLSL 4.00 §8.9.1 "Texture Query Functions"
// mesa: reject: 0:6(11): error: no function with name 'textureQueryLod'
#version 400
uniform sampler2D s;
void main() {
    vec2 l = textureQueryLod(s, vec2(0.5));
    gl_Position = vec4(l, 0.0, 1.0);
}
