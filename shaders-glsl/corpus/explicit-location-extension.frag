// GLSL 1.50 core with GL_ARB_explicit_attrib_location: layout(location = 0) fragment output, #ifdef on the extension macro.
#version 150 core
#extension GL_ARB_explicit_attrib_location : enable

in vec4 exColor;

#ifdef GL_ARB_explicit_attrib_location
layout(location = 0) out vec4 outColor;
#else
out vec4 outColor;
#endif

void main()
{
    outColor = vec4(exColor.rgb * exColor.a, exColor.a);
}
