// `class` is reserved for future use in every version. GLSL 1.10 §3.6 "Keywords"
// mesa: reject: 0:5(8): error: illegal use of reserved word `class'
#version 110
void main() {
    float class = 0.5;
    gl_FragColor = vec4(class);
}
