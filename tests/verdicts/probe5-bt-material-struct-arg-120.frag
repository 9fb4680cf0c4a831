// gl_FrontMaterial passed to `vec4 f(gl_MaterialParameters m)`. GLSL 1.20 §7.5 "Built-In Uniform State"
// mesa: accept
#version 120
vec4 f(gl_MaterialParameters m) { return m.diffuse * m.shininess; }
void main() {
    gl_FragColor = f(gl_FrontMaterial);
}
