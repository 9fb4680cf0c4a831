// Hard case: the lecture's blinn-phong vertex shader, passing normals of length NormalScale
// (the fragment shader normalizes them).
#version 330 core
uniform mat4 MVPMatrix;
uniform mat4 MVMatrix;
uniform mat3 NormalMatrix;
uniform float NormalScale;  // the length the normals reach the fragment shader with
in vec4 VertexColor;
in vec3 VertexNormal;
in vec4 VertexPosition;
out vec4 Color;
out vec3 Normal;
out vec4 Position; // eye-space position, for view and fog distances
void main() {
    Color = VertexColor;
    Normal = NormalScale * (NormalMatrix * VertexNormal);  // not unit length
    Position = MVMatrix * VertexPosition;
    gl_Position = MVPMatrix * VertexPosition;
}
