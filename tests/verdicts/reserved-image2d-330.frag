// `image2D` is reserved from 1.30 (a type from 4.20). GLSL 3.30 §3.6 "Keywords"
// mesa: reject: 0:5(8): error: illegal use of reserved word `image2D'
#version 330 compatibility
void main() {
    float image2D = 0.5;
    gl_FragColor = vec4(image2D);
}
