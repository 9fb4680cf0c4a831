// texture(isampler2D, vec2) returns ivec4, assigned to a vec4 (1.30 converts ivec4 to vec4 implicitly). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: accept
#version 130
uniform isampler2D s;
void main() {
    vec4 r = texture(s, vec2(0.5));
    gl_FragColor = r;
}
