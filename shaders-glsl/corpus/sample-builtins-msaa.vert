#version 400
// The vertex stage of sample-builtins-msaa.frag: the mesh, transformed.
uniform mat4 MVPMatrix;
in vec4 VertexPosition;

void main()
{
    gl_Position = MVPMatrix * VertexPosition;
}
