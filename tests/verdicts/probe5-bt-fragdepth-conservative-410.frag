// gl_FragDepth redeclared with layout(depth_greater) under GL_ARB_conservative_depth, then written from gl_FragCoord.z. GL_ARB_conservative_depth; GLSL 4.20 §4.4.2.3
// mesa: accept
#version 410
#extension GL_ARB_conservative_depth : enable
layout(depth_greater) out float gl_FragDepth;
out vec4 c;
void main() {
    gl_FragDepth = gl_FragCoord.z + 0.125;
    c = vec4(1.0);
}
