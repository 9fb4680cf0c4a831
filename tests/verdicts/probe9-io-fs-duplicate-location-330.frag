// Two fragment outputs with the same location (GLSL 3.30 §4.4.2: link error).
// mesa: reject: error: overlapping component is assigned to fragment shader outputs a and b (component=0)
#version 330
layout(location = 0) out vec4 a;
layout(location = 0) out vec4 b;
void main() {
    a = vec4(1.0);
    b = vec4(0.5);
}
