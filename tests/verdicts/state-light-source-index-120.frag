// gl_LightSource has gl_MaxLights elements: a constant index past them is an error
// mesa: reject: 0:5(17): error: array index must be < 8
#version 120
void main() {
    gl_FragColor = gl_LightSource[8].diffuse;
}
