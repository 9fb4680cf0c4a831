// shadow1D returns a vec4, not a float. GLSL 1.10 §8.7
// mesa: reject: 0:5(15): error: initializer of type vec4 cannot be assigned to variable of type float
#version 110
uniform sampler1DShadow s;
void main() { float d = shadow1D(s, vec3(0.5)); gl_FragColor = vec4(d); }
