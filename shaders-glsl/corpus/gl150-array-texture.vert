// GLSL 1.50 (core by default): output interface block with instance name, projector coordinates.
#version 150

in vec3 Position;
in vec2 TexCoord;
in float Layer;

uniform mat4 MVP;
uniform mat4 ProjectorMatrix;

out VertexData {
    vec2 uv;
    float layer;
    vec4 projCoord;
} vout;

void main()
{
    vout.uv = TexCoord;
    vout.layer = Layer;
    vout.projCoord = ProjectorMatrix * vec4(Position, 1.0);
    gl_Position = MVP * vec4(Position, 1.0);
}
