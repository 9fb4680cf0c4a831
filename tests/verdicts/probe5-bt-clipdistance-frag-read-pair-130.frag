// gl_ClipDistance redeclared with 2 elements in both stages; the fragment shader reads it as a float array. GLSL 1.30 §7.2 "Fragment Shader Special Variables"
// mesa: accept
#version 130
in float gl_ClipDistance[2];
void main() {
    float d = gl_ClipDistance[1] * 2.0 + gl_ClipDistance[0];
    gl_FragColor = vec4(d);
}
