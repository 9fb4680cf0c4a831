#version 120
// expect-error: 4:25 gl_LightSource
void main() {
    gl_FragColor = vec4(gl_LightSource[0].diffuse.rgb, 1.0);
}
