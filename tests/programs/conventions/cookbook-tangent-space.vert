// Cookbook family: a tangent frame from VertexTangent (w: handedness), light and view in tangent space.
#version 400
layout (location = 0) in vec3 VertexPosition;
layout (location = 1) in vec3 VertexNormal;
layout (location = 2) in vec2 VertexTexCoord;
layout (location = 3) in vec4 VertexTangent;
struct LightInfo {
    vec4 Position;
    vec3 L;
    vec3 La;
};
uniform LightInfo Light;
out vec3 LightDir;
out vec3 ViewDir;
out vec2 TexCoord;
uniform mat4 ModelViewMatrix;
uniform mat3 NormalMatrix;
uniform mat4 MVP;
void main() {
    vec3 norm = normalize(NormalMatrix * VertexNormal);
    vec3 tang = normalize(NormalMatrix * vec3(VertexTangent));
    vec3 binormal = normalize(cross(norm, tang)) * VertexTangent.w;
    mat3 toObjectLocal = mat3(tang.x, binormal.x, norm.x, tang.y, binormal.y, norm.y, tang.z, binormal.z, norm.z);
    vec3 pos = vec3(ModelViewMatrix * vec4(VertexPosition, 1.0));
    LightDir = toObjectLocal * (Light.Position.xyz - Light.Position.w * pos);
    ViewDir = toObjectLocal * normalize(-pos);
    TexCoord = VertexTexCoord;
    gl_Position = MVP * vec4(VertexPosition, 1.0);
}
