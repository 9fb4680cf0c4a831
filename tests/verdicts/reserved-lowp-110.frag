// `lowp` is an identifier in 1.10 (reserved in 1.20, a keyword from 1.30). GLSL 1.10 §3.6 "Keywords"
// mesa: accept
#version 110
void main() {
    float lowp = 0.5;
    gl_FragColor = vec4(lowp);
}
