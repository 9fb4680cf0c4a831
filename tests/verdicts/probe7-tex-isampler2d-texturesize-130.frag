// textureSize(isampler2D, int) returns ivec2. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform isampler2D s;
void main() {
    ivec2 z = textureSize(s, 0);
    gl_FragColor = vec4(vec2(z), 0.0, 1.0);
}
