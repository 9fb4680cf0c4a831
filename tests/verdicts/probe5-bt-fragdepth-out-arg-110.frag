// gl_FragDepth passed to `void g(out float x)`. GLSL 1.10 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 110
void g(out float x) { x = 0.5; }
void main() {
    g(gl_FragDepth);
    gl_FragColor = vec4(1.0);
}
