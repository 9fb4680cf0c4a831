// The fixed-function state is read-only in a shader
// mesa: reject: 0:5(2): error: assignment to read-only variable 'gl_LightSource'
#version 120
void main() {
    gl_LightSource[0].diffuse = vec4(1.0);
    gl_FragColor = gl_LightSource[0].diffuse;
}
