#version 410
// Double-precision vertex inputs (GLSL 4.10, GL_ARB_vertex_attrib_64bit): a dvec4 position, a
// dvec3 normal, a dmat2 and a double, at explicit locations (a dvec3 or dvec4 takes two).
// WebGPU has no 64-bit vertex formats: glsl-run reads 32-bit data and widens it; OpenGL is
// given the same values as doubles.
uniform mat4 MVPMatrix;
layout(location = 0) in dvec4 VertexPosition;
layout(location = 2) in dvec3 VertexNormal;
layout(location = 4) in dmat2 Shear;
layout(location = 6) in double Scale;
out vec3 Color;

void main()
{
    dvec2 bent = Shear * VertexNormal.xy;
    Color = abs(vec3(bent, VertexNormal.z)) * float(Scale);
    gl_Position = MVPMatrix * vec4(VertexPosition);
}
