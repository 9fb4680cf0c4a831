// `switch` is reserved before 1.30 (a keyword from 1.30). GLSL 1.20 §3.6 "Keywords"
// mesa: reject: 0:5(8): error: illegal use of reserved word `switch'
#version 120
void main() {
    float switch = 0.5;
    gl_FragColor = vec4(switch);
}
