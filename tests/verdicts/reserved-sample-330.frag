// `sample` is an identifier before 4.00 (a keyword from 4.00). GLSL 3.30 §3.6 "Keywords"
// mesa: accept
#version 330 compatibility
void main() {
    float sample = 0.5;
    gl_FragColor = vec4(sample);
}
