// A fragment output array at 0..1 overlapping another output at 1 is an error. GLSL 4.10 §4.3.8.2
// mesa: reject: error: overlapping component is assigned to fragment shader outputs color and extra (component=0)
#version 410
layout(location = 0) out vec4 color[2];
layout(location = 1) out vec4 extra;
void main() { color[0] = vec4(1.0); color[1] = vec4(0.5); extra = vec4(0.0); }
