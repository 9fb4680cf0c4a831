// GLSL 1.10: ftransform(), gl_MultiTexCoord0 copied into gl_TexCoord[0].
#version 110

void main()
{
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_Position = ftransform();
}
