// `break` outside any loop or switch (GLSL §6.4 "Jumps")
// mesa: reject: 0:5(30): error: break may only appear in a loop or a switch
#version 150
out vec4 c;
void main() { c = vec4(0.5); break; }
