// `layout(location = N)` on a vertex input in 1.30 with GL_ARB_explicit_attrib_location. GL_ARB_explicit_attrib_location
// mesa: accept
#version 130
void main() { gl_FragColor = vec4(1.0); }
