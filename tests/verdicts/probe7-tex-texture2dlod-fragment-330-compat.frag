// texture2DLod in a 3.30 compatibility fragment shader. GLSL 3.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 330 compatibility
uniform sampler2D s;
void main() {
    gl_FragColor = texture2DLod(s, vec2(0.5), 0.0);
}
