// A uniform array of structs holding samplers. GLSL 1.20 §4.1.7 "Samplers"
// mesa: accept
#version 120
struct S { sampler2D t; };
uniform S u[2];
void main() {
    gl_FragColor = texture2D(u[0].t, vec2(0.5)) + texture2D(u[1].t, vec2(0.5));
}
