// `flat out vec4` in the fragment shader (interpolation qualifiers on FS outputs; error?).
// mesa: reject: 0:4(1): error: interpolation qualifier 'flat' cannot be applied to fragment shader outputs
#version 150
void main() {
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);

}
