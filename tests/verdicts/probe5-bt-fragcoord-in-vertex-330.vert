// gl_FragCoord is a fragment-shader input: not declared in the vertex shader. GLSL 3.30 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:5(12): error: `gl_FragCoord' undeclared
#version 330
void main() {
    float d = gl_FragCoord.z * 0.5;
    gl_Position = vec4(d);
}
