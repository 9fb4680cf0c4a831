// The bias forms of texture are fragment-only ("bias ... not accepted in a vertex shader"). GLSL 1.30 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(16): error: no matching function for call to `texture(sampler2D, vec2, float)'; candidates are:
#version 130
void main() {
    gl_FragColor = vec4(1.0);
}
