// `filter` is reserved from 1.30. GLSL 1.30 §3.6 "Keywords"
// mesa: reject: 0:5(8): error: illegal use of reserved word `filter'
#version 330 compatibility
void main() {
    float filter = 0.5;
    gl_FragColor = vec4(filter);
}
