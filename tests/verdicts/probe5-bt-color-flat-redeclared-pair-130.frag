// gl_FrontColor redeclared `flat out`, gl_Color redeclared `flat in`: built-in varyings may take an interpolation qualifier. GLSL 1.30 §4.3.7 "Interpolation"
// mesa: accept
#version 130
flat in vec4 gl_Color;
void main() {
    gl_FragColor = gl_Color.bgra * 0.5;
}
