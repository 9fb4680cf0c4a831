// A const initialised from `texture2D`: texture lookups are excluded from constant expressions (GLSL 1.10 §4.3.3)
// mesa: reject: 0:5(30): error: initializer of const variable `k' must be a constant expression
#version 110
uniform sampler2D s;
void main() { const vec4 k = texture2D(s, vec2(0.5)); gl_FragColor = k; }
