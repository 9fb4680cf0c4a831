// `filter` is an identifier before 1.30 (reserved from 1.30). GLSL 1.20 §3.6 "Keywords"
// mesa: accept
#version 120
void main() {
    float filter = 0.5;
    gl_FragColor = vec4(filter);
}
