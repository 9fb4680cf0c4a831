// `08.5`: a float literal with a leading zero and digit 8 is a decimal float (GLSL §4.1.4 "Floats")
// mesa: accept
#version 120
void main() { float k = 08.5; gl_FragColor = vec4(k * 0.1); }
