// `continue` outside any loop (GLSL §6.4 "Jumps")
// mesa: reject: 0:4(41): error: continue may only appear in a loop
#version 120
void main() { gl_FragColor = vec4(0.5); continue; }
