// Double-precision vertex inputs are GLSL 4.10's (GL_ARB_vertex_attrib_64bit): not in 4.00.
// mesa: ?
#version 400
in dvec3 p;
void main() { gl_Position = vec4(vec3(p), 1.0); }
