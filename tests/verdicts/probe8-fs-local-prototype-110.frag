// A function prototype inside main's body (the GLSL grammar lets a function_prototype be a declaration statement; GLSL §6.1 "Function Definitions")
// mesa: accept
#version 110
float f(float x) { return x * 0.5; }
void main() {
    float f(float y);
    gl_FragColor = vec4(f(1.0));
}
