#version 330 core
// expect-error: 4:5 #error
#ifndef LIGHTS
    #error define LIGHTS before compiling this shader
#endif
out vec4 FragColor;
void main() { FragColor = vec4(1.0); }
