#version 150
// The fixed-function state is compatibility-profile only: GLSL 1.50 core has no gl_LightSource.
// expect-error: 6:19 `gl_LightSource` is not available in GLSL 150 core
out vec4 colour;
void main() {
    colour = vec4(gl_LightSource[0].diffuse.rgb, 1.0);
}
