// gl_Position.length() of a vec4 (an int, 4). GLSL 1.20 §7.1 "Vertex Shader Special Variables"
// mesa: reject: 0:6(10): error: length method on matrix only available with ARB_shading_language_420pack
#version 120
void main() {
    gl_FragColor = vec4(1.0);
}
