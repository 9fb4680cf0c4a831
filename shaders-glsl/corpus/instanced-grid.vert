// GLSL 3.30 core: instanced grid layout from gl_InstanceID with integer / and %, per-instance hue, std140 Matrices block without instance name.
#version 330 core

layout(std140) uniform Matrices {
    mat4 Projection;
    mat4 View;
};

layout(location = 0) in vec3 aPos;

uniform int uColumns = 10;
uniform float uSpacing = 1.5;

out vec3 vColor;
flat out int vInstance;

vec3 hue(float h)
{
    vec3 k = vec3(1.0, 2.0 / 3.0, 1.0 / 3.0);
    vec3 p = abs(fract(vec3(h) + k) * 6.0 - 3.0);
    return clamp(p - 1.0, 0.0, 1.0);
}

void main()
{
    int col = gl_InstanceID % uColumns;
    int row = gl_InstanceID / uColumns;
    vec3 offset = vec3(float(col), 0.0, float(row)) * uSpacing;
    vColor = hue(float(gl_InstanceID) / float(uColumns * uColumns));
    vInstance = gl_InstanceID;
    gl_Position = Projection * View * vec4(aPos + offset, 1.0);
}
