// Two fragment outputs with the same location (GLSL 3.30 §4.4.2: link error).
// mesa: reject: error: overlapping component is assigned to fragment shader outputs a and b (component=0)
#version 330
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
