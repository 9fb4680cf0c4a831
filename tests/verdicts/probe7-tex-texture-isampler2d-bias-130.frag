// texture(isampler2D, vec2, float bias) returns ivec4. GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform isampler2D s;
void main() {
    ivec4 r = texture(s, vec2(0.5), 1.0);
    gl_FragColor = vec4(r);
}
