// GLSL 3.30 core: view-space normals forwarded both smooth and flat for a normals-as-colour debug view.
#version 330 core

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModelView;
uniform mat4 uProjection;

out vec3 vNormal;
flat out vec3 vFaceNormal;

void main()
{
    mat3 nm = mat3(transpose(inverse(uModelView)));
    vNormal = nm * aNormal;
    vFaceNormal = vNormal;
    gl_Position = uProjection * uModelView * vec4(aPos, 1.0);
}
