// `break` in a function that is only called inside a loop: still outside a loop in the function (GLSL §6.4 "Jumps")
// mesa: reject: 0:4(12): error: break may only appear in a loop or a switch
#version 110
void f() { break; }
void main() { float s = 0.0; for (int i = 0; i < 2; i++) { s += 0.25; f(); } gl_FragColor = vec4(s); }
