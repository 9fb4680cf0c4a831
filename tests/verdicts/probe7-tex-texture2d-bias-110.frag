// texture2D(sampler2D, vec2, float bias) in a fragment shader. GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 110
uniform sampler2D s;
void main() {
    gl_FragColor = texture2D(s, vec2(0.5), 1.0);
}
