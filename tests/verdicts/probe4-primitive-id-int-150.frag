// gl_PrimitiveID is an `int` in the fragment shader (GLSL 1.50 §7.2).
// mesa: accept
#version 150
out vec4 c;
void main() {
    int k = gl_PrimitiveID % 3;
    c = vec4(float(k));
}
