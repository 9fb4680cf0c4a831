// Attribute names after a `vert` prefix (vertPosition, vertColor) and matrices mWorld, mView, mProj.
#version 120
attribute vec3 vertPosition;
attribute vec3 vertNormal;
varying vec3 fragNormal;
uniform mat4 mWorld;
uniform mat4 mView;
uniform mat4 mProj;
void main() {
    fragNormal = (mWorld * vec4(vertNormal, 0.0)).xyz;
    gl_Position = mProj * mView * mWorld * vec4(vertPosition, 1.0);
}
