// GLSL 1.30: in/out, integer vertex input, flat int/uint/ivec2 outputs, smooth/noperspective/centroid qualifiers, gl_VertexID, uint uniform.
#version 130

in vec3 Position;
in vec3 Color;
in int MaterialId;

uniform mat4 MVP;
uniform uint Seed;

flat out int vMaterial;
flat out uint vHash;
flat out ivec2 vCell;
smooth out vec3 vColor;
noperspective out vec2 vScreen;
centroid out vec2 vLocal;

void main()
{
    vMaterial = MaterialId;
    vHash = (uint(gl_VertexID) * 2654435761u) ^ Seed;
    vCell = ivec2(floor(Position.xz));
    vColor = Color;
    vec4 clip = MVP * vec4(Position, 1.0);
    vScreen = clip.xy / clip.w;
    vLocal = Position.xy;
    gl_Position = clip;
}
