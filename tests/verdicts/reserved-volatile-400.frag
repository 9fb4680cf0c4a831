// `volatile` is reserved before 4.20. GLSL 4.00 §3.6 "Keywords"
// mesa: reject: 0:5(8): error: illegal use of reserved word `volatile'
#version 400
void main() {
    float volatile = 0.5;
    gl_FragColor = vec4(volatile);
}
