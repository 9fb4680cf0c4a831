// the GL_EXT_texture_array macro guards texture-array code. GLSL 1.10 §3.3
// mesa: accept
#version 110
#ifdef GL_EXT_texture_array
#extension GL_EXT_texture_array : enable
uniform sampler2DArray s;
#endif
uniform vec3 q;
void main() {
#ifdef GL_EXT_texture_array
    gl_FragColor = texture2DArray(s, q);
#else
    gl_FragColor = vec4(q, 1.0);
#endif
}
