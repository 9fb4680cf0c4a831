// A function prototype inside main (taken by Mesa in GLSL 1.10) of a function defined only after main: Mesa refuses the link (the local declaration is not the global function). GLSL 1.10 §6.1
// mesa: reject: error: unresolved reference to function `twice'
#version 110
void main() {
    vec2 twice(vec2 v);
    gl_FragColor = vec4(twice(vec2(0.25)), 0.0, 1.0);
}
vec2 twice(vec2 v) { return v * 2.0; }
