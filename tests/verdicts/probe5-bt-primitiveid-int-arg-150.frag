// gl_PrimitiveID passed to `float f(int x)`. GLSL 1.50 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 150
out vec4 c;
float f(int x) { return float(x); }
void main() {
    c = vec4(f(gl_PrimitiveID));
}
