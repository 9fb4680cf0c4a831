// gl_PrimitiveID in the fragment shader is GLSL 1.50's: not in 1.30. GLSL 1.30 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:5(10): error: `gl_PrimitiveID' undeclared
#version 130
void main() {
    int k = gl_PrimitiveID * 2 - 1;
    gl_FragColor = vec4(float(k));
}
