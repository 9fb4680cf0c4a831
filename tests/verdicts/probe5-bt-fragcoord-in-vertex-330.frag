// gl_FragCoord is a fragment-shader input: not declared in the vertex shader. GLSL 3.30 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:5(12): error: `gl_FragCoord' undeclared
#version 330
out vec4 c;
void main() {
    c = vec4(1.0);
}
