// gl_LightSource.length() is gl_MaxLights. GLSL 1.20 §7.5 "Built-In Uniform State"
// mesa: accept
#version 120
void main() {
    int n = gl_LightSource.length();
    gl_FragColor = vec4(float(n - gl_MaxLights));
}
