// gl_PrimitiveID is read-only: passing it to an `out int` parameter is an error. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: reject: 0:7(4): error: function parameter 'out x' references the read-only variable 'gl_PrimitiveID'
#version 400
out vec4 c;
void g(out int x) { x = 1; }
void main() {
    g(gl_PrimitiveID);
    c = vec4(1.0);
}
