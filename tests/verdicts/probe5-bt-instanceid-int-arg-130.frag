// gl_InstanceID is GLSL 1.40's: not declared in 1.30. GLSL 1.30 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:6(23): error: `gl_InstanceID' undeclared
#version 130
void main() {
    gl_FragColor = vec4(1.0);
}
