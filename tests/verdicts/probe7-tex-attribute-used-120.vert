// A sampler declared as a vertex attribute and used in a lookup. GLSL 1.20 §4.3.3 "Attribute"
// mesa: reject: 0:4(1): error: image/sampler variables may only be declared as function parameters or uniform-qualified global variables
#version 120
attribute sampler2D a;
void main() {
    gl_Position = texture2DLod(a, vec2(0.5), 0.0);
}
