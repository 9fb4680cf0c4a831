// shadow1DLod is vertex-only in GLSL 1.10. GLSL 1.10 §8.7
// mesa: reject: 0:6(30): error: no function with name 'shadow1DLod'
#version 110
uniform sampler1DShadow s;
uniform vec4 q;
void main() { gl_FragColor = shadow1DLod(s, q.xyz, 0.0); }
