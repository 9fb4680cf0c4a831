// Streams generated from the mesh: a tangent and bitangent (aTangent, aBitangent) and a second set of texture coordinates.
#version 330 core
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (location = 2) in vec2 aTexCoords;
layout (location = 3) in vec3 aTangent;
layout (location = 4) in vec3 aBitangent;
layout (location = 5) in vec2 aTexCoords2;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
out vec3 FrameColor;
out vec2 Detail;
void main() {
    mat3 m = mat3(model);
    vec3 t = normalize(m * aTangent);
    vec3 b = normalize(m * aBitangent);
    vec3 n = normalize(m * aNormal);
    // Right-handed frame: cross(n, t) is the bitangent.
    float handed = dot(cross(n, t), b);
    FrameColor = vec3(0.5) + 0.5 * vec3(t.x, b.y, handed);
    Detail = aTexCoords2 * 8.0 + aTexCoords * 0.0;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
