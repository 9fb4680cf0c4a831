// The same uniform block with binding 1 in one stage and 2 in the other is a link error. GLSL 4.20 §4.4.5
// mesa: reject: error: explicit bindings for uniform `a' have differing values
#version 400
#extension GL_ARB_shading_language_420pack : require
layout(binding = 1) uniform B { vec4 a; };
void main() { gl_Position = a; }
