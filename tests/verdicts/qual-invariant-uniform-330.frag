// Only outputs (and the inputs they feed) can be invariant, not a uniform. GLSL 3.30 §4.6.1 "The Invariant Qualifier"
// mesa: reject: 0:4(1): error: `u' cannot be marked invariant; interfaces between shader stages only
#version 330
invariant uniform vec4 u;
out vec4 colour;
void main() {
    colour = u;
}
