// GLSL 1.50 compatibility: gl_Vertex/gl_Normal/gl_Color with user outputs, gl_NormalMatrix, gl_ModelViewMatrix, gl_FrontColor, ftransform().
#version 150 compatibility

out vec3 vNormal;
out vec3 vEyePos;

void main()
{
    vNormal = gl_NormalMatrix * gl_Normal;
    vEyePos = vec3(gl_ModelViewMatrix * gl_Vertex);
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
