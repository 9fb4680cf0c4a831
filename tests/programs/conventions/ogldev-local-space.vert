// ogldev family (the newer tutorials): only gWVP; normals and positions stay in the mesh's space.
#version 330
layout (location = 0) in vec3 Position;
layout (location = 1) in vec2 TexCoord;
layout (location = 2) in vec3 Normal;
uniform mat4 gWVP;
out vec2 TexCoord0;
out vec3 Normal0;
out vec3 LocalPos0;
void main() {
    gl_Position = gWVP * vec4(Position, 1.0);
    TexCoord0 = TexCoord;
    Normal0 = Normal;
    LocalPos0 = Position;
}
