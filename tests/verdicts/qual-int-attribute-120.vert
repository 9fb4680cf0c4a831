// Mesa takes an integer attribute in GLSL 1.20 (1.20 §4.3.3 still says float only). GLSL 1.20 §4.3.3 "Attribute"
// mesa: accept
#version 120
attribute int i;
void main() {
    gl_Position = vec4(float(i));
}
