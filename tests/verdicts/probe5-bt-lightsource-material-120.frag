// gl_LightSource[0].diffuse * gl_FrontMaterial.diffuse: vec4 arithmetic. GLSL 1.20 §7.5 "Built-In Uniform State"
// mesa: accept
#version 120
void main() {
    vec4 c = gl_LightSource[0].diffuse * gl_FrontMaterial.diffuse;
    gl_FragColor = c;
}
