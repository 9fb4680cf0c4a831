// Interpolation qualifiers do not apply to vertex shader inputs. GLSL 3.30 §4.3.9 "Interpolation"
// mesa: reject: 0:4(1): error: interpolation qualifier 'flat' cannot be applied to vertex shader inputs
#version 330
flat in vec4 p;
void main() {
    gl_Position = p;
}
