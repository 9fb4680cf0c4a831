// gl_LightSource[0].position in the compatibility profile. GLSL 3.30 §7.5 "Built-In Uniform State"
// mesa: accept
#version 330 compatibility
void main() {
    gl_FragColor = gl_LightSource[0].position * gl_FrontMaterial.diffuse.a;
}
