// A prototype with a `highp` parameter and a definition with `mediump`: precision qualifiers have no meaning on desktop GLSL (GLSL 1.30 §4.5 "Precision and Precision Qualifiers")
// mesa: accept
#version 130
float f(highp float x);
float f(mediump float x) { return x * 0.5; }
void main() { gl_FragColor = vec4(f(1.0)); }
