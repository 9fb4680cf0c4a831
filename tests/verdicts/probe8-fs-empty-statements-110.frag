// Empty statements `;;` in a function body (GLSL §6 "Statements and Structure": simple_statement includes an empty expression statement)
// mesa: accept
#version 110
void main() { ;; float s = 0.5; ; gl_FragColor = vec4(s); ; }
