// `gl_FragCoord.x > 10`: comparing a float with an int needs 1.20's implicit conversion. GLSL 1.10 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:5(11): error: could not implicitly convert operands to relational operator
#version 110
void main() {
    bool b = gl_FragCoord.x > 10;
    gl_FragColor = vec4(b ? 1.0 : 0.0);
}
