// A uniform initializer in 1.10 (uniform initializers arrive in 1.20). GLSL 1.10 §4.3.5 "Uniform"
// mesa: reject: 0:4(23): error: cannot initialize uniform s in GLSL 1.10 (GLSL 1.20 required)
#version 110
uniform sampler2D s = 0;
void main() {
    gl_FragColor = texture2D(s, vec2(0.5));
}
