// gl_NormalMatrix * gl_Normal is a vec3: assigning it to a vec4 is an error. GLSL 1.10 §7.5 "Built-In Uniform State"
// mesa: reject: 0:5(2): error: initializer of type vec3 cannot be assigned to variable of type vec4
#version 110
void main() {
    gl_FragColor = vec4(1.0);
}
