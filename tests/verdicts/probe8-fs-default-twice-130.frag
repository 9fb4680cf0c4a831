// Two `default:` labels in one switch (GLSL §6.2 "Selection")
// mesa: reject: 0:7(72): error: multiple default labels in one switch
#version 130
uniform int u;
void main() {
    float s = 0.0;
    switch (u) { default: s = 0.5; break; case 0: s = 0.25; break; default: s = 0.75; break; }
    gl_FragColor = vec4(s);
}
