// GLSL 1.10 attributes are float types only. GLSL 1.10 §4.3.3 "Attribute"
// mesa: reject: 0:4(1): error: vertex shader input / attribute cannot have type `int'
#version 110
attribute int i;
void main() {
    gl_Position = vec4(float(i));
}
