// `packed` is reserved before 1.40 (a layout qualifier from 1.40). GLSL 1.30 §3.6 "Keywords"
// mesa: reject: 0:5(8): error: illegal use of reserved word `packed'
#version 130
void main() {
    float packed = 0.5;
    gl_FragColor = vec4(packed);
}
