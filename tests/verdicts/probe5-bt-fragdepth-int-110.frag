// `gl_FragDepth = 1;`: int-to-float is implicit from 1.20. GLSL 1.10 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:5(2): error: value of type int cannot be assigned to variable of type float
#version 110
void main() {
    gl_FragDepth = 1;
    gl_FragColor = vec4(1.0);
}
