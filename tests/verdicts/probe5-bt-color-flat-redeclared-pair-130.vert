// gl_FrontColor redeclared `flat out`, gl_Color redeclared `flat in`: built-in varyings may take an interpolation qualifier. GLSL 1.30 §4.3.7 "Interpolation"
// mesa: accept
#version 130
flat out vec4 gl_FrontColor;
void main() {
    gl_Position = vec4(0.0);
    gl_FrontColor = vec4(0.25, 0.5, 0.75, 1.0);
}
