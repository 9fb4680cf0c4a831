// gl_FragCoord.xy is a vec2: assigning it to an ivec2 is an error (no float-to-int conversion). GLSL 3.30 §7.2 "Fragment Shader Special Variables"
// mesa: reject: 0:6(2): error: initializer of type vec2 cannot be assigned to variable of type ivec2
#version 330
out vec4 c;
void main() {
    ivec2 p = gl_FragCoord.xy;
    c = vec4(vec2(p), 0.0, 1.0);
}
