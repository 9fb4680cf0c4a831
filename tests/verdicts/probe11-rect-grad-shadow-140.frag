// textureGrad on sampler2DRectShadow. GLSL 1.40 §8.7
// mesa: accept
#version 140
uniform sampler2DRectShadow s;
in vec3 q;
out vec4 c;
void main() { c = vec4(textureGrad(s, q, dFdx(q.xy), dFdy(q.xy))); }
