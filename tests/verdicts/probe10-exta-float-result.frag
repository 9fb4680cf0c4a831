// shadow1DArray returns a vec4, not a float. EXT_texture_array
// mesa: reject: 0:6(15): error: initializer of type vec4 cannot be assigned to variable of type float
#version 110
#extension GL_EXT_texture_array : enable
uniform sampler1DArrayShadow s;
void main() { float f = shadow1DArray(s, vec3(0.5, 1.0, 0.5)); gl_FragColor = vec4(f); }
