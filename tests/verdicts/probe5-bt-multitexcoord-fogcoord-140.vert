// gl_MultiTexCoord0 (vec4) scaled by gl_FogCoord (float). GLSL 1.40 §7.3 "Vertex Shader Built-In Attributes"
// mesa: reject: 0:5(16): error: `gl_MultiTexCoord0' undeclared
#version 140
void main() {
    gl_Position = gl_MultiTexCoord0 * gl_FogCoord;
}
