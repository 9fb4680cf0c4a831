// `layout(location = N)` on a vertex input in 1.50 with GL_ARB_explicit_attrib_location. GL_ARB_explicit_attrib_location
// mesa: accept
#version 150

out vec4 color;
void main() { color = vec4(1.0); }
