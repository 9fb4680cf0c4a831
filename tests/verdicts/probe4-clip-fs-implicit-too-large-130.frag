// gl_ClipDistance has at most gl_MaxClipDistances (8) elements: index 8 is out of range.
// mesa: reject: 0:5(22): error: `gl_ClipDistance' array size cannot be larger than gl_MaxClipDistances (8)
#version 130
void main() {
    gl_FragColor = vec4(gl_ClipDistance[8], 0.0, 0.0, 1.0);
}
