// texture2D takes a sampler2D only; there is no texture2D(isampler2D). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(22): error: no matching function for call to `texture2D(isampler2D, vec2)'; candidates are:
#version 130
uniform isampler2D s;
void main() {
    gl_FragColor = vec4(texture2D(s, vec2(0.5)));
}
