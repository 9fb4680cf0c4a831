// The bias forms are fragment-only: "The bias parameter is not accepted in a vertex shader." GLSL 1.10 §8.7 "Texture Lookup Functions"
// mesa: reject: 0:6(16): error: no matching function for call to `texture2D(sampler2D, vec2, float)'; candidates are:
#version 110
void main() {
    gl_FragColor = vec4(1.0);
}
