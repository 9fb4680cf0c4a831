// `int main()`: main must return void (GLSL §6.1 "Function Definitions")
// mesa: reject: 0:4(5): error: main() must return void
#version 120
int main() { gl_FragColor = vec4(0.5); return 0; }
