// GLSL 1.40: layout(std140) uniform block without instance name, gl_InstanceID and gl_VertexID, inverse() and transpose(), vec3 uniform array.
#version 140

layout(std140) uniform Matrices {
    mat4 Projection;
    mat4 View;
};

uniform mat4 Model;
uniform vec3 Offsets[16];

in vec3 Position;
in vec3 Normal;

out vec3 vNormal;
out vec3 vWorld;
flat out int vInstance;

void main()
{
    vec3 offset = Offsets[gl_InstanceID];
    vec4 world = Model * vec4(Position, 1.0) + vec4(offset, 0.0);
    mat3 normalMatrix = transpose(inverse(mat3(Model)));
    vNormal = normalMatrix * Normal;
    vWorld = world.xyz;
    vInstance = gl_InstanceID + (gl_VertexID & 0);
    gl_Position = Projection * View * world;
}
