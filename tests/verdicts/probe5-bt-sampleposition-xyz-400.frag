// gl_SamplePosition is a vec2: .xyz is an error. GLSL 4.00 §7.1 "Built-In Language Variables"
// mesa: reject: 0:6(11): error: invalid swizzle / mask `xyz'
#version 400
out vec4 c;
void main() {
    vec3 p = gl_SamplePosition.xyz;
    c = vec4(p, 1.0);
}
