// gl_TexCoord not redeclared: .length() of an unsized array is an error. GLSL 1.20 §7.6 "Varying Variables"
// mesa: reject: 0:5(10): error: length called on unsized array only available with ARB_shader_storage_buffer_object
#version 120
void main() {
    int n = gl_TexCoord.length();
    gl_FragColor = vec4(float(n));
}
