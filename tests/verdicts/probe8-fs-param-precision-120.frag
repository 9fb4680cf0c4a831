// A `highp` precision qualifier on a parameter in 1.20: precision qualifiers come with GLSL 1.30 (§4.5 "Precision and Precision Qualifiers")
// mesa: reject: 0:4(9): error: illegal use of reserved word `highp'
#version 120
float f(highp float x) { return x; }
void main() { gl_FragColor = vec4(f(0.5)); }
