// `layout(location = 0, index = 1)` in 1.50 with GL_ARB_explicit_attrib_location only: `index` comes from GL_ARB_blend_func_extended (or 3.30). GL_ARB_explicit_attrib_location, GL_ARB_blend_func_extended
// mesa: accept
#version 150
#extension GL_ARB_explicit_attrib_location : require
layout(location = 0, index = 0) out vec4 color;
layout(location = 0, index = 1) out vec4 second;
void main() { color = vec4(1.0); second = vec4(0.5); }
