#version 400

uniform mat4 P;
uniform mat4 V;
uniform mat4 M;

in vec4 position;

void main() {
    gl_Position = P * V * M * position;
}
