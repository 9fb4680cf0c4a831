// GLSL 1.50 core with #extension GL_ARB_explicit_attrib_location : enable for layout(location) vertex inputs.
#version 150 core
#extension GL_ARB_explicit_attrib_location : enable

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec4 inColor;

uniform mat4 uProjection;
uniform mat4 uModelView;

out vec4 exColor;

void main()
{
    exColor = inColor;
    gl_Position = uProjection * uModelView * vec4(inPosition, 1.0);
}
