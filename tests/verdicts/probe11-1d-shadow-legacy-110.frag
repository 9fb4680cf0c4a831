// shadow1D with a bias and shadow1DProj in a fragment shader. GLSL 1.10 §8.7
// mesa: accept
#version 110
uniform sampler1DShadow s;
uniform vec4 q;
void main() { gl_FragColor = shadow1D(s, q.xyz, 0.5) + shadow1DProj(s, q) + shadow1DProj(s, q, -0.5); }
