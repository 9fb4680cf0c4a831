// `input` is reserved for future use. GLSL 3.30 §3.6 "Keywords"
// mesa: reject: 0:5(8): error: illegal use of reserved word `input'
#version 330 compatibility
void main() {
    float input = 0.5;
    gl_FragColor = vec4(input);
}
