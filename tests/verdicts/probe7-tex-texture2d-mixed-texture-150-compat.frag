// texture2D and texture side by side in 1.50 compatibility. GLSL 1.50 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 150 compatibility
uniform sampler2D s;
void main() {
    gl_FragColor = texture2D(s, vec2(0.5)) + texture(s, vec2(0.25));
}
