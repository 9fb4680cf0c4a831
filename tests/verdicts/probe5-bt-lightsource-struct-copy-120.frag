// gl_LightSource[1] copied into a gl_LightSourceParameters variable. GLSL 1.20 §7.5 "Built-In Uniform State"
// mesa: accept
#version 120
void main() {
    gl_LightSourceParameters ls = gl_LightSource[1];
    gl_FragColor = ls.position + ls.ambient;
}
