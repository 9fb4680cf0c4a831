// Attribute names with an `_in` suffix (vertCoordinates_in, vertNormal_in) and *Transform matrices.
#version 330 core
layout (location = 0) in vec3 vertCoordinates_in;
layout (location = 1) in vec3 vertNormal_in;
uniform mat4 modelViewTransform;
uniform mat4 projectionTransform;
uniform mat3 normalTransform;
out vec3 vertNormal;
out vec3 vertPosition;
void main() {
    vec4 p = modelViewTransform * vec4(vertCoordinates_in, 1.0);
    gl_Position = projectionTransform * p;
    vertPosition = p.xyz;
    vertNormal = normalTransform * vertNormal_in;
}
