// A `layout(row_major)` block member in 1.30 with GL_ARB_uniform_buffer_object. GL_ARB_uniform_buffer_object
// mesa: accept
#version 130
#extension GL_ARB_uniform_buffer_object : require
uniform B { layout(row_major) mat4 m; };
void main() { gl_FragColor = m * vec4(1.0); }
